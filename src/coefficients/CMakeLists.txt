# The database, and the model families' coefficient schemas: the registry (schema.cc) and one row
# per built-in family (families/).
shipfit_add_library(coefficients SOURCES term.cc schema.cc database.cc families/abkowitz.cc families/mmg.cc
                    families/harbour.cc
                    DEPS shipfit::core PRIVATE_DEPS tinyxml2::tinyxml2)
