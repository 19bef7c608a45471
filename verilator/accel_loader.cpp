// load_accel_model(): dlopen a plugin made by build_accel_plugin.sh and ask it for a model.
#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "verilator/accel_model.hpp"

namespace mppi::vl {

namespace {

using Create = void (*)(std::unique_ptr<AccelModel>*, int, const char* const*);

// A plugin stays loaded for the life of the process: its models' code (their destructors
// included) lives in it, and a model may outlive any one caller's scope.
Create plugin_entry(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, Create> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(path); it != loaded.end()) return it->second;
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + ": no such RTL model plugin (built by verilator/build_accel_plugin.sh)");
  // RTLD_LOCAL: each plugin carries its own Verilator runtime and its own Vmppi_accel.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(path + ": cannot load RTL model plugin: " + dlerror());
  auto create = reinterpret_cast<Create>(dlsym(handle, "mppi_accel_create"));
  if (!create) throw std::runtime_error(path + ": not an RTL model plugin (no mppi_accel_create)");
  loaded[path] = create;
  return create;
}

}  // namespace

std::unique_ptr<AccelModel> load_accel_model(const std::string& path, const std::vector<std::string>& args) {
  const Create create = plugin_entry(std::filesystem::absolute(path).string());
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::unique_ptr<AccelModel> model;
  create(&model, static_cast<int>(argv.size()), argv.data());
  if (!model) throw std::runtime_error(path + ": the plugin made no model");
  return model;
}

std::string accel_plugin_path(const std::string& name) {
  if (name.find('/') != std::string::npos || name.ends_with(".so")) return name;
  return std::string(MPPI_ACCEL_PLUGIN_DIR) + "/libmppi_accel_" + name + ".so";
}

std::vector<std::string> built_accel_designs() {
  std::vector<std::string> out;
  const std::string list = MPPI_ACCEL_DESIGNS;  // ","-separated, from CMake
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t to = std::min(list.find(',', from), list.size());
    if (to > from) out.push_back(list.substr(from, to - from));
    from = to + 1;
  }
  return out;
}

}  // namespace mppi::vl
