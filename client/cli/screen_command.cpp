// landslide screen --volume V --thickness S --speed VS --depth H --angle A [--width B]
//                  [--density RHO] [--porosity N] [--distance X]...
// Heller & Hager (2010) impulse-wave estimate from the server, with the validity checks.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "scenefile/scene_file.hpp"

namespace landslide::cli {

Runner add_screen_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("screen", "instant empirical wave estimate (Heller & Hager 2010)");
  auto req = std::make_shared<v1::ScreenRequest>();
  auto distances = std::make_shared<std::vector<double>>();
  auto num = [&](const char* flag, const char* help, void (v1::ScreenRequest::*set)(double), bool required) {
    auto* opt = cmd->add_option_function<double>(flag, [req, set](double v) { ((*req).*set)(v); }, help);
    if (required) opt->required();
  };
  num("--volume", "slide bulk volume V, m^3 (per metre of width for 2D)", &v1::ScreenRequest::set_slide_volume, true);
  num("--thickness", "slide thickness s, m", &v1::ScreenRequest::set_slide_thickness, true);
  num("--speed", "slide impact speed V_s, m/s", &v1::ScreenRequest::set_slide_speed, true);
  num("--depth", "still-water depth h, m", &v1::ScreenRequest::set_water_depth, true);
  num("--angle", "slope angle α, degrees", &v1::ScreenRequest::set_slope_angle_deg, true);
  num("--width", "channel width b, m (default 1)", &v1::ScreenRequest::set_channel_width, false);
  num("--density", "slide bulk density, kg/m^3 (default 1620)", &v1::ScreenRequest::set_slide_density, false);
  num("--porosity", "slide porosity n (default 0.35)", &v1::ScreenRequest::set_porosity, false);
  cmd->add_option("--distance", *distances, "distance x from the impact, m (repeatable)");
  return [cmd, req, distances, &global]() -> int {
    if (!*cmd) return -1;
    for (double x : *distances) req->add_distances(x);
    Connection conn(global);
    v1::ScreenResponse r;
    auto ctx = conn.context();
    const auto status = conn.stub().Screen(ctx.get(), *req, &r);
    if (!status.ok()) return report_rpc_error("screen", status);
    if (global.json) {
      std::cout << scenefile::message_to_json(r, false, true) << "\n";
      return kOk;
    }
    std::printf("impulse product P = %.3f  (F = %.2f, S = %.2f, M = %.2f)\n", r.impulse_product(), r.froude(),
                r.relative_thickness(), r.relative_mass());
    std::printf("max amplitude a_M = %.4g m, max height H_M = %.4g m at x_M = %.4g m, period T_M = %.3g s\n",
                r.max_amplitude(), r.max_height(), r.max_location(), r.max_period());
    for (const auto& w : r.at_distances()) {
      std::printf("  x = %-8.4g H = %.4g m  a = %.4g m  T = %.3g s%s\n", w.x(), w.height(), w.amplitude(), w.period(),
                  w.beyond_peak() ? "" : "  (near field: maxima)");
    }
    for (const auto& c : r.ranges()) {
      if (!c.inside()) {
        std::fprintf(stderr, "warning: %s = %.3g is outside the experiments' range [%.3g, %.3g]\n",
                     c.parameter().c_str(), c.value(), c.min(), c.max());
      }
    }
    std::printf("inside validity ranges: %s\n", r.inside_validity() ? "yes" : "no");
    return kOk;
  };
}

}  // namespace landslide::cli
