#include "planner/io/expectation_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>

#include "geometry/errors/input_file.hpp"
#include "planner/io/internal/yaml_reader.hpp"

namespace pushgrasp::planner {

namespace {

using yaml::Describe;
using yaml::Field;
using yaml::MapFields;
using yaml::Reader;

/// `field` as one of `names` (a scalar), reported with the allowed names otherwise.
std::optional<std::string> ReadChoice(Reader& reader, const Field& field, const std::vector<std::string>& names) {
  const std::optional<std::string> value = reader.ReadName(field);
  if (!value) return std::nullopt;
  if (std::find(names.begin(), names.end(), *value) == names.end()) {
    reader.Error(field, "unknown value " + yaml::Quoted(*value) + " (allowed: " + yaml::JoinNames(names) + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<std::vector<std::string>> ReadNames(Reader& reader, const Field& field) {
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a sequence of object names, got " + Describe(field.value));
    return std::nullopt;
  }
  std::vector<std::string> names;
  bool ok = true;
  for (std::size_t i = 0; i < field.value.size(); ++i) {
    const std::optional<std::string> name = reader.ReadName(yaml::Element(field, i, field.value[i]));
    if (name) names.push_back(*name);
    ok = ok && name.has_value();
  }
  if (!ok) return std::nullopt;
  return names;
}

const std::vector<std::string> kStatuses = {"found", "no_plan", "time_limit"};
const std::vector<std::string> kPlanners = {"pushing", "pick-and-place"};
const std::vector<std::string> kMovingKinds = {"sweep", "pickup", "push-grasp"};

ActionKind KindNamed(const std::string& name) {
  if (name == "sweep") return ActionKind::kSweep;
  if (name == "pickup") return ActionKind::kPickUp;
  return ActionKind::kPushGrasp;
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

}  // namespace

PlanExpectation ParsePlanExpectation(const std::string& text, const std::string& file_name) {
  const YAML::Node root = yaml::ParseDocument(text, file_name, "expectation file");
  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of expectations (planner, status, moves, moved_by, max_moves, "
                      "failure_contains), got " + Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top, {"planner", "status", "moves", "moved_by", "max_moves", "failure_contains"});
  PlanExpectation expected;
  expected.file = file_name;
  if (const std::optional<Field> f = fields.Required("planner")) {
    if (const std::optional<std::string> v = ReadChoice(reader, *f, kPlanners))
      expected.planner = *v == "pushing" ? PlannerKind::kPushing : PlannerKind::kPickAndPlace;
  }
  if (const std::optional<Field> f = fields.Required("status")) {
    if (const std::optional<std::string> v = ReadChoice(reader, *f, kStatuses)) {
      expected.status = *v == "found" ? PlanStatus::kFound : *v == "no_plan" ? PlanStatus::kNoPlan
                                                                            : PlanStatus::kTimeLimit;
    }
  }
  if (const std::optional<Field> f = fields.Optional("moves")) expected.moves = ReadNames(reader, *f);
  if (const std::optional<Field> f = fields.Optional("moved_by")) {
    if (reader.ExpectMap(*f)) {
      for (const auto& entry : f->value) {
        const Field key_field{f->path, YAML::Node(), entry.first};
        const std::optional<std::string> object = reader.ReadName(key_field);
        if (!object) continue;
        const Field value{yaml::ChildPath(f->path, *object), entry.first, entry.second};
        if (const std::optional<std::string> kind = ReadChoice(reader, value, kMovingKinds))
          expected.moved_by[*object] = KindNamed(*kind);
      }
    }
  }
  if (const std::optional<Field> f = fields.Optional("max_moves")) expected.max_moves = reader.ReadInt(*f, 0, 1000);
  if (const std::optional<Field> f = fields.Optional("failure_contains")) {
    expected.failure_contains = reader.ReadName(*f);
  }
  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  return expected;
}

PlanExpectation LoadPlanExpectation(const std::string& path) {
  return ParsePlanExpectation(ReadInputFile(path, "expectation file", kMaxExpectationFileBytes), path);
}

std::vector<std::string> UnmetExpectations(const PlanExpectation& expected, const Plan& plan) {
  std::vector<std::string> unmet;
  if (plan.planner != expected.planner)
    unmet.push_back("planner: expected " + ToString(expected.planner) + ", the plan is " + ToString(plan.planner));
  if (plan.status != expected.status) {
    unmet.push_back("status: expected " + ToString(expected.status) + ", got " + ToString(plan.status) +
                    (plan.failure.empty() ? "" : " (" + plan.failure + ")"));
  }
  std::vector<std::string> moved;
  for (std::size_t k = 0; k + 1 < plan.steps.size(); ++k) moved.push_back(plan.steps[k].action.object);
  if (expected.moves) {
    std::vector<std::string> want = *expected.moves, got = moved;
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    if (want != got) unmet.push_back("moves: expected " + Join(*expected.moves) + ", the plan moves " + Join(moved));
  }
  for (const auto& entry : expected.moved_by) {
    // Named copies: Clang 14 cannot capture structured bindings in the lambda below.
    const std::string& object = entry.first;
    const ActionKind kind = entry.second;
    const auto step = std::find_if(plan.steps.begin(), plan.steps.end(),
                                   [&](const PlanStep& s) { return s.action.object == object; });
    if (step == plan.steps.end() || step + 1 == plan.steps.end()) {
      unmet.push_back("moved_by: expected '" + object + "' moved by a " + ToString(kind) + ", it is not moved");
    } else if (step->action.kind != kind) {
      unmet.push_back("moved_by: expected '" + object + "' moved by a " + ToString(kind) + ", it is moved by a " +
                      ToString(step->action.kind));
    }
  }
  if (expected.max_moves && static_cast<int>(moved.size()) > *expected.max_moves) {
    unmet.push_back("max_moves: expected at most " + std::to_string(*expected.max_moves) + ", the plan moves " +
                    std::to_string(moved.size()) + " (" + Join(moved) + ")");
  }
  if (expected.failure_contains && plan.failure.find(*expected.failure_contains) == std::string::npos) {
    unmet.push_back("failure_contains: expected the reason to contain '" + *expected.failure_contains + "', it is '" +
                    plan.failure + "'");
  }
  return unmet;
}

}  // namespace pushgrasp::planner
