#include "cli/settings_file.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace shadowfit::cli {
namespace {

// One JSON value as an option's text ("fit-shadowed", "4", "0.5"); nullopt for anything else.
std::optional<std::string> valueText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return v.dump();
  return std::nullopt;
}

// The file given with --settings among `arguments`, if any.
std::optional<std::string> settingsPath(const std::vector<std::string>& arguments) {
  for (std::size_t i = 1; i < arguments.size(); ++i) {
    if (arguments[i] == "--settings") {
      if (i + 1 >= arguments.size()) throw std::invalid_argument("--settings needs a FILE.json");
      return arguments[i + 1];
    }
    if (arguments[i].rfind("--settings=", 0) == 0) return arguments[i].substr(11);
  }
  return std::nullopt;
}

nlohmann::json readObject(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("settings file '" + path + "' cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json root = nlohmann::json::parse(text.str(), nullptr, false);
  if (root.is_discarded()) throw std::invalid_argument("settings file '" + path + "' is not JSON");
  if (!root.is_object()) throw std::invalid_argument("settings file '" + path + "' must be one JSON object of option names and values");
  return root;
}

// The file's entry `key` as arguments: --key VALUE, --key for true, nothing for false.
std::vector<std::string> entryArguments(const std::string& path, const std::string& key, const nlohmann::json& value) {
  const std::string option = "--" + key;
  if (value.is_boolean()) return value.get<bool>() ? std::vector<std::string>{option} : std::vector<std::string>{};
  std::string text;
  if (value.is_array()) {
    for (const nlohmann::json& v : value) {
      const std::optional<std::string> t = valueText(v);
      if (!t) throw std::invalid_argument("settings file '" + path + "': '" + key + "' lists something that is no string or number");
      text += (text.empty() ? "" : ",") + *t;
    }
  } else if (const std::optional<std::string> t = valueText(value)) {
    text = *t;
  } else {
    throw std::invalid_argument("settings file '" + path + "': '" + key + "' must be a string, a number, true/false or a list");
  }
  return {option, text};
}

}  // namespace

void addSettingsOption(CLI::App& command) {
  command.add_option("--settings", "Options from a JSON file: {\"technique\": \"fit-shadowed\", \"size\": \"640x360\", \"inset\": true}, "
                                   "the command's own option names without dashes; the command line wins over the file")
      ->type_name("FILE.json");
}

std::vector<std::string> expandSettingsFile(const std::vector<std::string>& arguments,
                                            const std::function<bool(const std::string&)>& hasOption) {
  const std::optional<std::string> path = settingsPath(arguments);
  if (!path) return arguments;
  std::set<std::string> given;  // the options the command line sets itself
  for (std::size_t i = 1; i < arguments.size(); ++i)
    if (arguments[i].rfind("--", 0) == 0) given.insert(arguments[i].substr(2, arguments[i].find('=') - 2));
  std::vector<std::string> out(arguments.begin(), arguments.begin() + 1);  // the command
  const nlohmann::json root = readObject(*path);
  for (const auto& [key, value] : root.items()) {
    if (key == "settings") throw std::invalid_argument("settings file '" + *path + "' cannot name another settings file");
    if (!hasOption(key))
      throw std::invalid_argument("settings file '" + *path + "': " + arguments[0] + " has no option --" + key + " (see 'shadowfit " +
                                  arguments[0] + " --help')");
    if (given.count(key) != 0) continue;
    for (std::string& a : entryArguments(*path, key, value)) out.push_back(std::move(a));
  }
  out.insert(out.end(), arguments.begin() + 1, arguments.end());
  return out;
}

}  // namespace shadowfit::cli
