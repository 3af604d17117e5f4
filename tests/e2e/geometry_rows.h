#pragma once
// θ_S per column of one sensor row of a setup, as `photogonio geometry --row` writes it: the
// angles the e2e tests compare a setup's geometry with.
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio::test {

// Column → θ_S (degrees) of `row` under `setup`, through `photogonio geometry` written to `out`;
// columns off the cylinder (θ_S "nan" or empty) are left out.
inline std::map<int, double> theta_s_of_row(const std::filesystem::path& setup, int row,
                                            const std::filesystem::path& out) {
  const auto r = run_cli("geometry " + q(setup) + " --row " + std::to_string(row) + " --out " + q(out) +
                         " --quiet --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv(out);
  std::map<int, double> m;
  const std::size_t c = t.column_index("column"), s = t.column_index("theta_s_deg");
  for (std::size_t i = 0; i < t.row_count(); ++i)
    if (t.text(i, s) != "nan" && !t.text(i, s).empty()) m[static_cast<int>(t.number(i, c))] = t.number(i, s);
  return m;
}

}  // namespace photogonio::test
