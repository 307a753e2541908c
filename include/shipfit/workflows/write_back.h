// Write-back of fitted coefficients into a coefficient set, with their provenance: the one place
// that `shipfit fit`, the study report, the GUI's "accept fit" and the Python package share.
//
//   const std::vector<FittedCoefficient> fitted = FittedCoefficients(model, summary);
//   WriteBackOptions options;
//   options.source = "shipfit fit to trials/turn35.csv";
//   WriteBack(fitted, options, &set);          // values, std errors, provenance="fitted", date, source
//
// Values are in the set's own (stored) convention: FittedCoefficients() applies the model's
// convention signs, so no caller flips a sign.
#ifndef SHIPFIT_WORKFLOWS_WRITE_BACK_H_
#define SHIPFIT_WORKFLOWS_WRITE_BACK_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "shipfit/coefficients/database.h"
#include "shipfit/identification/identify.h"
#include "shipfit/models/model.h"

namespace shipfit {

// One fitted coefficient in the set's own (stored) convention.
struct FittedCoefficient {
  std::string name;
  double start = 0.0;       // the value the fit started from
  double value = 0.0;
  double std_error = -1.0;  // < 0: not available
  bool at_bound = false;
};

// The fit's estimates in the stored convention, in the summary's order.
std::vector<FittedCoefficient> FittedCoefficients(const Model& model, const IdentificationSummary& summary);

// The fit's correlation matrix in the stored convention (rows and columns in the summary's order:
// entry (a, b) flips with the product of the two convention signs); 0 x 0 without a covariance.
Eigen::MatrixXd StoredCorrelation(const Model& model, const IdentificationSummary& summary);

struct WriteBackOptions {
  // Significant digits of the written value and standard error text; 0 writes the shortest text
  // that reads back to the same double (Quantity::FromValue). `shipfit fit` writes 7 and 3.
  int value_digits = 7;
  int std_error_digits = 3;
  std::string source;  // e.g. "shipfit fit to a.csv b.csv"
  std::string date;    // ISO date; "" = today (UTC)
};

// Sets value, std_error, provenance = fitted, date and source of every fitted coefficient.
// @throws InputError naming a coefficient that is not in the set (then nothing is changed).
void WriteBack(const std::vector<FittedCoefficient>& fitted, const WriteBackOptions& options, CoefficientSet* set);

// "shipfit fit to a.csv b.csv": the provenance source of a fit to these trial files.
std::string FitSource(const std::string& tool, const std::vector<std::string>& trial_files);

// Today's date, ISO 8601 (UTC).
std::string TodayUtc();

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_WRITE_BACK_H_
