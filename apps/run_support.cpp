#include "apps/run_support.hpp"

#include "apps/testbench/rtl_controller.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "apps/csim/csim_controller.hpp"
#include "golden/mppi_solver.hpp"

namespace mppi::cli {

std::string default_tracks_dir() { return std::string(MPPI_VECTORS_DIR) + "/tracks"; }

std::vector<Track> load_tracks(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("track", 0) == 0 && e.path().extension() == ".csv")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir + ": no track*.csv files");
  std::vector<Track> tracks;
  for (const auto& f : files) tracks.push_back(load_track(f));
  return tracks;
}

std::vector<vectors::TransactionFile> load_recorded(const std::string& dir, const Params& p) {
  std::vector<vectors::TransactionFile> files;
  std::error_code ec;
  const std::vector<std::string> paths =
      std::filesystem::is_regular_file(dir, ec) ? std::vector<std::string>{dir} : vectors::list_transaction_files(dir);
  for (const auto& path : paths) {
    files.push_back(vectors::load_transactions(path));
    vectors::require_params(files.back(), p, path);
  }
  return files;
}

int track_number(const std::string& name) {
  const auto pos = name.find_first_of("0123456789");
  if (pos == std::string::npos) return 0;
  int n = 0;
  const auto r = std::from_chars(name.data() + pos, name.data() + name.size(), n);
  if (r.ec != std::errc()) throw std::invalid_argument("track name '" + name + "': number out of range");
  return n;
}

int& knob(hls::FormatKnobs& k, const std::string& name) {
  if (name == "state") return k.state_f;
  if (name == "control") return k.control_f;
  if (name == "cost") return k.cost_f;
  if (name == "weight") return k.weight_f;
  if (name == "cordic") return k.cordic;
  throw std::invalid_argument("unknown kernel knob '" + name + "' (state, control, cost, weight, cordic)");
}

hls::FormatKnobs parse_knobs(const std::vector<std::string>& assignments) {
  hls::FormatKnobs k;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--kernel '" + a + "': expected knob=value");
    int& slot = knob(k, a.substr(0, eq));
    try {
      std::size_t used = 0;
      slot = std::stoi(a.substr(eq + 1), &used);
      if (used != a.size() - eq - 1 || slot < 0 || slot > 40) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("--kernel '" + a + "': value must be an integer in [0, 40]");
    }
  }
  return k;
}

ControllerFactory controller_factory(const std::string& name, const hls::FormatKnobs& knobs) {
  if (name == "golden")
    return [](const Params& p) -> std::unique_ptr<Controller> { return std::make_unique<MppiSolver>(p); };
  // The C simulation's result does not depend on the lane count; 4 is the paper design's.
  const hls::KernelFormats fmt = hls::make_formats(knobs);
  if (name == "csim")
    return [fmt](const Params& p) -> std::unique_ptr<Controller> {
      return std::make_unique<CsimController>(p, 4, CsimController::Arithmetic::kFixed, fmt);
    };
  if (name == "csim-double")
    return [fmt](const Params& p) -> std::unique_ptr<Controller> {
      return std::make_unique<CsimController>(p, 4, CsimController::Arithmetic::kDouble, fmt);
    };
  // The Verilated accelerator: the generated design has the default formats.
  if (name == "rtl" || name.starts_with("rtl:")) {
    if (!(knobs == hls::FormatKnobs{}))
      throw std::invalid_argument("controller 'rtl': the generated design has the default formats; --kernel does not apply");
    const std::string design = name == "rtl" ? "auto" : name.substr(4);
    return [design](const Params& p) -> std::unique_ptr<Controller> { return std::make_unique<tb::RtlController>(p, design); };
  }
  throw std::invalid_argument("unknown controller '" + name +
                              "' (available: golden, csim, csim-double, rtl, rtl:<design or plugin .so>)");
}

nlohmann::json to_json(const ClosedLoopResult& r, bool with_path) {
  nlohmann::json j = {
      {"track", r.track},
      {"start", r.start},
      {"success", r.success},
      {"failure", r.failure},
      {"steps", r.steps},
      {"lap_time_s", r.lap_time},
      {"mean_cross_track_m", r.mean_cross_track},
      {"max_cross_track_m", r.max_cross_track},
      {"compute_ms", {{"mean", r.compute_mean_ms}, {"p50", r.compute_p50_ms}, {"p99", r.compute_p99_ms}}},
  };
  for (const auto& [name, value] : r.counters) j["counters"][name] = value;
  if (with_path) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& p : r.path) path.push_back({p[0], p[1]});
    j["path"] = std::move(path);
  }
  return j;
}

nlohmann::json to_json(const ExperimentSummary& s) {
  nlohmann::json counters = nlohmann::json::object();
  for (const auto& [name, value] : s.counters) counters[name] = value;
  return {{"tests", s.tests},
          {"successes", s.successes},
          {"success_rate", s.success_rate},
          {"mean_cross_track_cm", s.mean_cross_track_cm},
          {"max_cross_track_cm", s.max_cross_track_cm},
          {"compute_mean_ms", s.compute_mean_ms},
          {"compute_p99_ms", s.compute_p99_ms},
          {"counters", counters}};
}

void parse_shard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard '" + text + "': expected I/N, e.g. 0/4");
  }
  if (count < 1 || index < 0 || index >= count)
    throw std::invalid_argument("--shard '" + text + "': need 0 <= I < N");
}

}  // namespace mppi::cli
