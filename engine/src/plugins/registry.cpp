#include "haptic/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "haptic/device_profile.hpp"
#include "haptic/hints.hpp"
#include "haptic/errors.hpp"

namespace haptic {
namespace {

namespace fs = std::filesystem;

// Loaded libraries are never unloaded: objects a plugin created (and their
// vtables) must not outlive its code, and unloading under a running servo
// thread is never safe. The list itself is leaked on purpose.
std::vector<std::shared_ptr<boost::dll::shared_library>>& loaded_libraries() {
  static auto* libraries = new std::vector<std::shared_ptr<boost::dll::shared_library>>();
  return *libraries;
}

bool looks_like_plugin(const fs::path& p) {
  return p.extension() == ".so" && p.filename().string().starts_with("libhaptic_");
}

std::vector<std::string> names_of(const std::vector<PluginInfo>& plugins, PluginKind kind) {
  std::vector<std::string> out;
  for (const auto& p : plugins)
    if (p.kind == kind) out.push_back(p.name);
  return out;
}

// "found: a, b" or, with none at all, "found no stabilizer plugins" ("none" is a plugin's name too).
std::string found_text(const std::vector<std::string>& names, PluginKind kind) {
  if (names.empty()) return std::string("found no ") + to_string(kind) + " plugins";
  std::string out = "found: ";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

}  // namespace

PluginRegistry::PluginRegistry() : search_path_(default_search_path()) {}
PluginRegistry::PluginRegistry(std::vector<fs::path> search_path) {
  for (const auto& dir : search_path) add_search_dir(dir);
}
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::default_search_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("HAPTIC_PLUGIN_PATH")) {
    std::stringstream in(env);
    std::string dir;
    while (std::getline(in, dir, ':'))
      if (!dir.empty()) dirs.emplace_back(dir);
  }
  // The core library lives in <prefix>/lib (build tree: build/lib); plugins
  // in <prefix>/lib/haptic/plugins, in both trees.
  std::error_code ec;
  fs::path core = boost::dll::this_line_location().parent_path().string();
  const fs::path canonical = fs::weakly_canonical(core, ec);
  if (!ec) core = canonical;
  dirs.push_back((core / HAPTIC_PLUGIN_SUBDIR).lexically_normal());
  return dirs;
}

void PluginRegistry::add_search_dir(const fs::path& dir) {
  const fs::path absolute = fs::absolute(dir).lexically_normal();
  if (std::find(search_path_.begin(), search_path_.end(), absolute) == search_path_.end()) {
    search_path_.push_back(absolute);
    scanned_ = false;
  }
}

const PluginInfo& PluginRegistry::add(const PluginDescriptor* d, const fs::path& path) {
  const std::string origin = path.empty() ? "statically registered plugin" : path.string();
  if (d == nullptr) throw PluginError(origin + ": the descriptor function returned null");
  if (d->abi_version != kPluginAbiVersion)
    throw PluginError(origin + ": built for plugin ABI version " + std::to_string(d->abi_version) +
                      ", this engine has ABI version " + std::to_string(kPluginAbiVersion) +
                      "; rebuild the plugin against this engine's headers");
  if (d->kind != PluginKind::device && d->kind != PluginKind::collision &&
      d->kind != PluginKind::stabilizer)
    throw PluginError(origin + ": unknown plugin kind " +
                      std::to_string(static_cast<std::uint32_t>(d->kind)));
  if (d->name == nullptr || *d->name == '\0')
    throw PluginError(origin + ": the descriptor has no name");
  const bool has_factory = (d->kind == PluginKind::device && d->create_device) ||
                           (d->kind == PluginKind::collision && d->create_collision) ||
                           (d->kind == PluginKind::stabilizer && d->create_stabilizer);
  if (!has_factory)
    throw PluginError(origin + ": the descriptor of " + to_string(d->kind) + " plugin \"" +
                      d->name + "\" has no " + to_string(d->kind) + " factory");
  for (const auto& p : plugins_) {
    if (p.descriptor == d) return p;  // the same plugin registered twice: a no-op
    if (p.kind == d->kind && p.name == d->name)
      throw PluginError(origin + ": a " + std::string(to_string(d->kind)) + " plugin named \"" +
                        d->name + "\" is already loaded from " +
                        (p.path.empty() ? std::string("the application") : p.path.string()));
  }
  plugins_.push_back(PluginInfo{d->kind, d->name, d->version ? d->version : "",
                                d->description ? d->description : "", path, d});
  return plugins_.back();
}

void PluginRegistry::register_static(DescriptorFunction* function) {
  if (function == nullptr) throw PluginError("register_static: null descriptor function");
  add(function(), {});
}

const PluginInfo& PluginRegistry::load_file(const fs::path& file) {
  const fs::path path = fs::absolute(file).lexically_normal();
  for (const auto& p : plugins_)
    if (p.path == path) return p;
  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    // rtld_now: resolve every symbol here, not lazily inside the first servo tick.
    library->load(path.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(path.string() + ": cannot load the library: " + e.what());
  }
  if (!library->has("haptic_plugin_descriptor"))
    throw PluginError(path.string() +
                      ": not a haptic plugin: it exports no haptic_plugin_descriptor "
                      "(HAPTIC_EXPORT_PLUGIN missing?)");
  loaded_libraries().push_back(library);
  auto& function = library->get_alias<DescriptorFunction>("haptic_plugin_descriptor");
  return add(function(), path);
}

void PluginRegistry::scan() {
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file() && looks_like_plugin(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // deterministic: first in path order wins
    for (const auto& f : files) {
      const fs::path path = fs::absolute(f).lexically_normal();
      if (std::find(scanned_files_.begin(), scanned_files_.end(), path) != scanned_files_.end())
        continue;
      scanned_files_.push_back(path);
      try {
        load_file(path);
      } catch (const PluginError& e) {
        refused_.push_back({path, e.what()});
      }
    }
  }
  scanned_ = true;
}

const PluginInfo& PluginRegistry::get(PluginKind kind, const std::string& name) {
  auto find = [&]() -> const PluginInfo* {
    for (const auto& p : plugins_)
      if (p.kind == kind && p.name == name) return &p;
    return nullptr;
  };
  if (const auto* p = find()) return *p;
  if (!scanned_) scan();
  if (const auto* p = find()) return *p;
  const std::vector<std::string> names = names_of(plugins_, kind);
  const std::string hint = did_you_mean(name, names);
  std::string message = std::string("unknown ") + to_string(kind) + " plugin \"" + name + "\"" +
                        (hint.empty() ? "; " : hint + " ") + found_text(names, kind) + " (searched:";
  for (const auto& dir : search_path_) message += " " + dir.string();
  message += ")";
  for (const auto& r : refused_) message += "; refused " + r.path.string() + ": " + r.reason;
  throw PluginError(message);
}

std::vector<PluginInfo> PluginRegistry::plugins() const { return plugins_; }

Config PluginRegistry::configure(PluginKind kind, const PluginSection& section) {
  const PluginInfo* info = nullptr;
  try {
    info = &get(kind, section.plugin);
  } catch (const PluginError& e) {
    throw SceneError(section.where + ".plugin: " + e.what());
  }
  const PluginDescriptor& d = *info->descriptor;
  if (kind != PluginKind::device)
    return validate_config(section.config, d.keys, d.key_count, section.where,
                           "plugin \"" + std::string(d.name) + "\"");
  // Device plugins accept the profile and simulation keys and their own.
  const std::vector<ConfigKey> keys = device_keys({d.keys, d.key_count});
  return validate_config(section.config, keys.data(), keys.size(), section.where,
                         "plugin \"" + std::string(d.name) + "\"");
}

std::unique_ptr<Device> PluginRegistry::create_device(const PluginSection& section,
                                                      PluginContext context) {
  const Config config = configure(PluginKind::device, section);
  context.config = &config;
  return get(PluginKind::device, section.plugin).descriptor->create_device(context);
}

std::unique_ptr<CollisionBackend> PluginRegistry::create_collision(const PluginSection& section,
                                                                   PluginContext context) {
  const Config config = configure(PluginKind::collision, section);
  context.config = &config;
  return get(PluginKind::collision, section.plugin).descriptor->create_collision(context);
}

std::unique_ptr<Stabilizer> PluginRegistry::create_stabilizer(const PluginSection& section,
                                                              PluginContext context) {
  const Config config = configure(PluginKind::stabilizer, section);
  context.config = &config;
  return get(PluginKind::stabilizer, section.plugin).descriptor->create_stabilizer(context);
}

}  // namespace haptic
