#pragma once
// The claim bookkeeping shared by the proof programs: every claim counts the cases it checked and keeps
// its first counterexample; the report prints `proved ID: statement [N checks]` or
// `refuted ID: counterexample [F of N checks fail]` per claim, then `N proved, M refuted`.
#include <deque>
#include <iostream>
#include <string>

namespace metree::proofs {

struct Claim {
  std::string id;
  std::string statement;
  long cases = 0;
  long failures = 0;
  std::string counterexample;

  /// One case: `why` builds the counterexample text, only for the first failure.
  template <class Why>
  void check(bool ok, Why&& why) {
    ++cases;
    if (ok) return;
    if (failures == 0) counterexample = why();
    ++failures;
  }
};

/// A deque, so that references to earlier claims stay valid while later ones are added.
inline std::deque<Claim>& claims() {
  static std::deque<Claim> all;
  return all;
}

inline Claim& claim(std::string id, std::string statement) {
  claims().push_back(Claim{std::move(id), std::move(statement), 0, 0, {}});
  return claims().back();
}

/// Runs the proof steps; prints the report; the exit status: 0 when nothing is refuted. A claim that
/// checked no case counts as refuted, and so does an exception (`run_id` names that claim).
template <class Steps>
int run_proof(const std::string& run_id, Steps&& steps) {
  try {
    steps();
  } catch (const std::exception& x) {
    std::cout << "refuted " << run_id << ": the proof stopped with an exception: " << x.what()
              << "\n0 proved, 1 refuted\n";
    return 1;
  }
  int proved = 0, refuted = 0;
  for (const Claim& c : claims()) {
    if (c.failures == 0 && c.cases > 0) {
      ++proved;
      std::cout << "proved " << c.id << ": " << c.statement << " [" << c.cases << " checks]\n";
    } else {
      ++refuted;
      std::cout << "refuted " << c.id << ": "
                << (c.cases == 0 ? "no case was checked"
                                 : c.counterexample + " [" + std::to_string(c.failures) + " of " +
                                       std::to_string(c.cases) + " checks fail]")
                << "\n";
    }
  }
  std::cout << proved << " proved, " << refuted << " refuted\n";
  return refuted == 0 ? 0 : 1;
}

}  // namespace metree::proofs
