#include "app/sweep_plan.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/compaction_cli.hpp"

namespace rdem {
namespace {

// The shortest decimal that reads back as the same double (std::to_chars).
std::string number(const nlohmann::json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v.get<double>()).ptr;
  return std::string(text, end);
}

std::string quotedIfNeeded(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string("_./=:,+-").find(c) != std::string::npos;
  });
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The options that `args` give to `rdem compact`.
CompactionOptions parsed(const std::vector<std::string>& args) {
  CLI::App probe;
  CompactionOptions o;
  addCompactionOptions(probe, o, /*withAlphaList=*/false);
  bool resumeOrSkip = false;
  probe.add_flag("--continue", resumeOrSkip);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  probe.parse(reversed);
  return o;
}

}  // namespace

std::vector<std::string> compactArguments(const CompactionOptions& point) {
  const nlohmann::json given = nlohmann::json::parse(point.toJson());
  const nlohmann::json defaults = nlohmann::json::parse(CompactionOptions().toJson());
  std::vector<std::string> args;
  for (const auto& [key, value] : given.items()) {
    const bool always = key == "alpha" || key == "seed" || key == "out" || key == "checkpoint_every";
    if (!always && value == defaults.at(key)) continue;
    if (key == "shape_alpha") throw std::logic_error("a point's shape alpha has no option of rdem compact");
    std::string flag = "--" + key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    if (value.is_boolean()) {
      if (!value.get<bool>()) throw std::logic_error("option " + flag + " is a flag: it cannot be false");
      args.push_back(flag);
      continue;
    }
    args.push_back(flag);
    if (value.is_array()) {
      for (const nlohmann::json& v : value) args.push_back(number(v));
    } else if (value.is_string()) {
      args.push_back(value.get<std::string>());
    } else {
      args.push_back(number(value));
    }
  }
  // The grain and the point first, as a user writes them; the folder and the flags last.
  const auto rank = [](const std::string& flag) {
    const std::vector<std::string> first = {"--shape", "--shape-file", "--name", "--alpha", "--seed"};
    const auto at = std::find(first.begin(), first.end(), flag);
    if (at != first.end()) return static_cast<int>(at - first.begin());
    return flag == "--out" ? 100 : 50;
  };
  std::vector<std::vector<std::string>> groups;
  for (const std::string& a : args) {
    if (a.rfind("--", 0) == 0) groups.emplace_back();
    groups.back().push_back(a);
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [&](const auto& a, const auto& b) { return rank(a.front()) < rank(b.front()); });
  args.clear();
  for (const auto& g : groups) args.insert(args.end(), g.begin(), g.end());
  args.push_back("--continue");
  if (parsed(args).toJson() != point.toJson())
    throw std::logic_error("the plan's arguments do not give the point's options back");
  return args;
}

std::string sweepPlan(const std::string& rdem, const std::vector<CompactionOptions>& points, long checkpointEvery) {
  std::string plan;
  for (CompactionOptions point : points) {
    point.checkpointEvery = checkpointEvery > 0 ? checkpointEvery : 10000;
    // A job may start in another working directory than the plan was written in.
    point.outDirectory = std::filesystem::absolute(point.outDirectory).lexically_normal().string();
    std::string line = quotedIfNeeded(rdem) + " compact";
    for (const std::string& a : compactArguments(point)) line += " " + quotedIfNeeded(a);
    plan += line + "\n";
  }
  return plan;
}

std::string thisExecutable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

}  // namespace rdem
