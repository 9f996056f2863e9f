#include "backbone/run_result.hpp"

namespace bijam {

void Parameters::set(const std::string& key, ParameterValue v) {
  for (auto& kv : values)
    if (kv.first == key) {
      kv.second = std::move(v);
      return;
    }
  values.emplace_back(key, std::move(v));
}

const ParameterValue* Parameters::find(const std::string& key) const {
  for (const auto& kv : values)
    if (kv.first == key)
      return &kv.second;
  return nullptr;
}

const Trace* RunResult::trace(const std::string& branch) const {
  for (const auto& t : traces)
    if (t.branch == branch)
      return &t;
  return nullptr;
}

} // namespace bijam
