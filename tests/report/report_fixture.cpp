#include "report_fixture.h"

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "photogonio/brdf/registry.h"
#include "photogonio/colour/checker.h"
#include "photogonio/colour/colorchecker.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::report::testing {

namespace {

nlohmann::json ward(double kd_scale, double alpha) {
  return {{"model", "ward"},
          {"channels", {"r", "g", "b"}},
          {"params",
           {{"kd", {0.30 * kd_scale, 0.18 * kd_scale, 0.08 * kd_scale}},
            {"ks", {0.06, 0.05, 0.04}},
            {"alpha", alpha}}}};
}

}  // namespace

colour::ColourMatrix write_colour_calibration(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "colour");
  const auto camera = colour::generic_camera();
  const auto checker =
      colour::simulate_checker(camera, colour::illuminant_from_spec("A"), colour::colorchecker_patches());
  write_text_atomic(dir / "colour" / "sensitivities.csv", colour::camera_csv(camera));
  write_json_atomic(dir / "camera_to_xyz.json", colour::matrix_json(checker.matrix));
  write_text_atomic(dir / "colour" / "checker_patches.csv",
                    colour::checker_patches_csv(checker.evaluation, camera.channels));
  write_json_atomic(dir / "colour" / "checker_summary.json",
                    colour::checker_summary_json(checker.evaluation));
  return checker.matrix;
}

void write_synthetic_run(const std::filesystem::path& dir) {
  const auto truth = brdf::make_model(ward(1.0, 0.12), "truth");
  measure::SampleTable t;
  t.channels = {"r", "g", "b"};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  struct Row {
    std::string id;
    double theta_l, theta_s;
  };
  std::vector<Row> rows;
  for (double theta_l : {0.0, -20.0, -40.0})
    for (double theta_s = -60.0; theta_s <= 60.0; theta_s += 3.0)
      if (std::abs(theta_l - theta_s) < 80.0)
        rows.push_back({"L" + std::to_string(static_cast<int>(theta_l)), theta_l, theta_s});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double ii = deg_to_rad(rows[i].theta_l - rows[i].theta_s), ir = deg_to_rad(-rows[i].theta_s);
    const Eigen::Vector3d l(std::sin(ii), 0.0, std::cos(ii)), v(std::sin(ir), 0.0, std::cos(ir));
    measure::Sample s;
    s.light_id = rows[i].id;
    s.theta_l_deg = rows[i].theta_l;
    s.column = static_cast<int>(i);
    s.theta_s_deg = rows[i].theta_s;
    s.theta_i_deg = std::abs(rad_to_deg(ii));
    s.phi_i_deg = ii >= 0 ? 0.0 : 180.0;
    s.theta_r_deg = std::abs(rad_to_deg(ir));
    s.phi_r_deg = ir >= 0 ? 0.0 : 180.0;
    s.inplane_i_deg = rad_to_deg(ii);
    s.inplane_r_deg = rad_to_deg(ir);
    s.lx = l.x();
    s.ly = 0.0;
    s.lz = l.z();
    s.vx = v.x();
    s.vy = 0.0;
    s.vz = v.z();
    const Eigen::ArrayXd f = truth->eval_one(l, v);
    for (int c = 0; c < 3; ++c) {
      const double beta = kPi * f[c];
      s.beta.push_back(beta * (1.0 + 0.01 * noise(rng)));
      s.u_beta.push_back(0.01 * beta);
    }
    s.flags = 0;
    t.append(s);
  }
  t.metadata = {{"setup", {{"cylinder", {{"radius_mm", 56.0}}}, {"camera", {{"distance_mm", 630.0}}}}},
                {"provenance", {{"software", "photogonio"}, {"command", "synthetic test run"}}}};
  measure::write_sample_table(t, dir / "samples.csv");
  const auto matrix = write_colour_calibration(dir);
  std::filesystem::create_directories(dir / "comparison");
  CsvWriter per_sample({"light_id", "theta_l_deg", "column", "inplane_i_deg", "inplane_r_deg", "covered",
                        "mirrored", "used", "Y_ours", "u_Y_ours", "Y_ref"});
  const double white_y = matrix.to_xyz.row(1).sum();
  for (std::size_t i = 0; i < t.size(); ++i) {
    double y_ours = 0.0, y_ref = 0.0;
    const Eigen::Vector3d l(t.lx[i], t.ly[i], t.lz[i]), v(t.vx[i], t.vy[i], t.vz[i]);
    const Eigen::ArrayXd f = truth->eval_one(l, v);
    for (int c = 0; c < 3; ++c) {
      y_ours += matrix.to_xyz(1, c) * t.beta(static_cast<Eigen::Index>(i), c) / white_y;
      y_ref += matrix.to_xyz(1, c) * kPi * f[c] / white_y;
    }
    per_sample.row({t.light_id[i], format_number(t.theta_l_deg[i]), std::to_string(t.column[i]),
                    format_number(t.inplane_i_deg[i]), format_number(t.inplane_r_deg[i]), "1", "0", "1",
                    format_number(y_ours), format_number(0.01 * y_ours), format_number(y_ref)});
  }
  write_text_atomic(dir / "comparison" / "per_sample.csv", per_sample.str());
  CsvWriter per_light({"light_id", "theta_l_deg", "samples", "compared", "delta_err_p_g", "mean_delta_uv"});
  for (const auto& id : t.light_ids()) per_light.row({id, "0", "41", "41", "0.8", "0.0004"});
  write_text_atomic(dir / "comparison" / "per_light.csv", per_light.str());

  auto fit_json = [](const nlohmann::json& model, double cost) {
    nlohmann::json params = nlohmann::json::array();
    const auto& p = model["params"];
    const char* ch[3] = {"r", "g", "b"};
    for (const std::string name : {"kd", "ks"})
      for (int c = 0; c < 3; ++c)
        params.push_back({{"label", name + "[" + ch[c] + "]"},
                          {"name", name},
                          {"channel", ch[c]},
                          {"value", p[name][c]},
                          {"u", 0.02 * p[name][c].get<double>()},
                          {"lower", 0.0},
                          {"upper", 1.0},
                          {"status", "free"}});
    params.push_back({{"label", "alpha"},
                      {"name", "alpha"},
                      {"value", p["alpha"]},
                      {"u", 0.003},
                      {"lower", 0.01},
                      {"upper", 1.0},
                      {"status", "free"}});
    return nlohmann::json{
        {"model", model},
        {"cost", {{"name", "m2"}, {"value", cost}}},
        {"evaluations", 1234},
        {"time_s", 0.5},
        {"seed", 1},
        {"train", {{"lights", {"L0", "L-20", "L-40"}}, {"metrics", {{"rms", cost}, {"delta_err_p", 2.5}}}}},
        {"parameters", params}};
  };
  write_json_atomic(dir / "fit_ward.json", fit_json(ward(1.01, 0.121), 0.0012));
  write_json_atomic(dir / "fit_ward_wide.json", fit_json(ward(0.95, 0.2), 0.004));

  CsvWriter summary({"model", "cost", "value", "delta_err_p"});
  summary.row({"ward", "m2", "0.0012", "2.5"});
  summary.row({"ward_wide", "m2", "0.004", "6.1"});
  write_text_atomic(dir / "summary.csv", summary.str());

  CsvWriter study({"subset", "subset_size", "model", "cost", "delta_err_p", "delta_e_uv"});
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int size = 1; size <= 3; ++size)
    for (int k = 0; k < 12; ++k)
      for (const std::string model : {"ward", "lafortune"})
        study.row({"s" + std::to_string(k), std::to_string(size), model, "m2",
                   format_number(10.0 / size * (0.5 + u(rng))), format_number(0.01 / size * (0.5 + u(rng)))});
  write_text_atomic(dir / "study.csv", study.str());
}

}  // namespace photogonio::report::testing
