// ReadStudy (shipfit/workflows/study.h) on any bytes, written to study.xml in a private folder (the
// study's folder, where its relative names are looked up first) that holds the files a study may name (mariner.xml, truth.xml, two trials, a rudder table). Inputs
// that might name a device or a pipe are skipped (fuzz_util.h).
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "shipfit/core/error.h"
#include "shipfit/workflows/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shipfit;
  static const std::string study = fuzz::Sandbox({"coefficients/mariner.xml", "trials/mariner/truth.xml",
                                                 "fuzz/data/turn35.csv", "fuzz/data/zigzag20.csv",
                                                 "fuzz/data/rudder.csv"}) + "/study.xml";
  const std::string text = fuzz::Text(data, size);
  if (fuzz::MayNameSpecialFiles(text)) return 0;
  fuzz::Put(study, text);
  try {
    const Study s = ReadStudy(study);
    (void)s.set();
  } catch (const InputError&) {
  }
  return 0;
}
