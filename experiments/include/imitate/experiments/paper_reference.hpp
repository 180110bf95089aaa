// The paper's reference numbers the report compares with (specs/paper_reference.yaml): the
// conference paper's protocol and figures, and the journal version's trial counts. The file is
// built into the library; a copy is installed beside the default spec
// (share/imitate/specs/paper_reference.yaml).
#pragma once

#include <string>

namespace imitate {

struct PaperReference {
  struct Conference {
    std::string title, venue;
    int starts = 0;                          ///< start positions
    int runs = 0;                            ///< runs per start
    double trial_cap = 0.0;                  ///< trials before a run counts as failed
    double typical_trials_to_success = 0.0;  ///< Fig. 5
    int ds_alone_succeeds_from = 0;          ///< the DS alone succeeds from this start upwards
    std::string hardest_starts;              ///< what the paper says, in words
    std::string starts_with_a_failing_run;   ///< Fig. 8, in words
  } conference;
  struct Journal {
    std::string title, venue;
    int runs = 0;
    double trial_cap = 0.0;
    double trials_to_first_success = 0.0;
    double trials_to_convergence = 0.0;
    double mean_trials_ds_rl = 0.0;          ///< DS + RL
    double mean_trials_rl_without_ds = 0.0;  ///< RL alone
    double ratio_without_to_with_ds = 0.0;   ///< as the paper states it (rounded)
  } journal;
};

/// Parses the YAML of specs/paper_reference.yaml. Throws InputError naming `source`, the line
/// and the key for a syntax error, an unknown or missing key, or a value of the wrong type.
PaperReference parsePaperReference(const std::string& yaml_text, const std::string& source);
/// As parsePaperReference, from a file.
PaperReference loadPaperReference(const std::string& path);
/// The text of specs/paper_reference.yaml as built into the library.
const char* builtinPaperReferenceYaml();
/// The built-in reference, parsed.
const PaperReference& builtinPaperReference();

}  // namespace imitate
