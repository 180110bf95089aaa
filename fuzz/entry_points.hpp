// The parsers the fuzzers exercise, each behind one entry point that takes the raw input text and
// runs the parser as the real code does (the in-memory function the file loader calls). Shared by
// the libFuzzer harnesses (fuzz_<target>.cpp) and the regression replay test
// (tests/fuzz/fuzz_regressions_test.cpp), so both run the same code.
//
// The contract every entry point must keep, for any bytes: return (accepted) or throw
// imitate::InputError (rejected, with a message naming where and what). Anything else (another
// exception, a crash, a sanitizer report, a hang, a huge allocation) is a bug in the parser.
#pragma once

#include <string>
#include <vector>

namespace imitate::fuzz {

/// core: demonstrations CSV (parseDemoCsv, as readDemoCsv).
void demonstrationsCsv(const std::string& text);
/// collision: scene YAML (parseScene, as loadScene).
void sceneYaml(const std::string& text);
/// experiments: experiment spec YAML (parseExperimentSpec, as loadExperimentSpec).
void experimentSpec(const std::string& text);
/// experiments: a benchmark suite's family file (parseSuiteFamily, as loadSuiteFamily, which
/// resolves each arm's template once), then three more draws of each arm.
void suiteFamily(const std::string& text);
/// experiments: a solution library's JSON lines (SolutionLibrary::parse, as load), then a
/// nearest and a regression proposal for every family and arm in it.
void solutionLibrary(const std::string& text);
/// core: model JSON (velocityModelFromJson, as loadVelocityModel).
void modelJson(const std::string& text);
/// experiments: problem JSON of `imitate problem` (setupFromDescriptionText, as
/// setupFromDescription: it also builds the problem and checks the hash).
void problemJson(const std::string& text);
/// CLI: one line of `imitate evaluate` (parseEvaluateLine for a 3 x 2 problem); an error answer
/// is thrown as InputError carrying its text.
void evaluateLine(const std::string& text);

struct Target {
  const char* name;  ///< as in fuzz/corpus/<name>/ and fuzz_<name>
  void (*run)(const std::string& text);
};
/// Every target, in a fixed order.
const std::vector<Target>& targets();

}  // namespace imitate::fuzz
