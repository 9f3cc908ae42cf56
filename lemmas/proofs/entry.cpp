// Running and reporting one entry; see lemmas/proofs/entry.hpp.
#include "lemmas/proofs/entry.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::proofs {

EntryResult run_entry(const EntrySpec& spec, const prover::Options& options) {
  const auto t0 = std::chrono::steady_clock::now();
  EntryResult r;
  r.id = spec.id;
  bool all_proved = true, any_refuted = false;
  for (const Part& p : spec.parts) {
    r.parts.push_back(prover::prove(p.claim, options));
    const prover::Result& pr = r.parts.back();
    r.boxes += pr.boxes;
    all_proved = all_proved && pr.status == Status::proved;
    any_refuted = any_refuted || pr.status == Status::refuted;
  }
  r.status = any_refuted ? Status::refuted : all_proved ? Status::proved : Status::undecided;
  if (spec.extra) r.extra = spec.extra();
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json to_json(const EntrySpec& spec, const EntryResult& r) {
  nlohmann::json j;
  j["id"] = spec.id;
  j["statement"] = spec.statement;
  j["domain"] = spec.domain;
  j["reduction"] = spec.reduction;
  if (!spec.twin_of.empty()) j["twin_of"] = spec.twin_of;
  j["status"] = prover::to_string(r.status);
  j["expected"] = prover::to_string(spec.expected);
  j["as_expected"] = r.status == spec.expected;
  j["boxes"] = r.boxes;
  j["time_s"] = r.time_s;
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.parts.size() && i < r.parts.size(); ++i) {
    nlohmann::json pj = prover::to_json(r.parts[i], spec.parts[i].claim.variables);
    pj["name"] = spec.parts[i].name;
    pj["claim"] = spec.parts[i].claim.name;
    pj["box"] = prover::box_json(spec.parts[i].claim.domain, spec.parts[i].claim.variables);
    if (r.parts[i].witness && spec.witness_in_statement) {
      pj["witness_in_statement"] = spec.witness_in_statement(i, *r.parts[i].witness);
    }
    parts.push_back(pj);
  }
  j["parts"] = parts;
  if (!r.extra.is_null()) {
    for (auto it = r.extra.begin(); it != r.extra.end(); ++it) j[it.key()] = it.value();
  }
  return j;
}

}  // namespace ftaudit::lemmas::proofs
