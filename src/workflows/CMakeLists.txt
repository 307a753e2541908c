# The workflows: one library function per job a front end runs (fit setup and write-back, simulation
# with its run file, validation, the study, the analyses' JSON documents). The CLI, the GUI, the
# report and the Python package call these; none keeps its own copy (docs/architecture.md).
file(GLOB SHIPFIT_WORKFLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
shipfit_add_library(workflows SOURCES ${SHIPFIT_WORKFLOW_SOURCES}
  DEPS shipfit::identification shipfit::prediction shipfit::analysis shipfit::estimation shipfit::verification
  PRIVATE_DEPS tinyxml2::tinyxml2)
