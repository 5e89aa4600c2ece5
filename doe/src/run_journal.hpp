#pragma once
// A calibration's runs kept as they finish, one JSON line each, so that an interrupted calibration
// (hours of DEM runs) resumes where it stopped: a run whose engine, parameters and seed are in the
// journal is taken from it rather than run again.

#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "ptdoe/sim/schema.hpp"

namespace ptdoe::doe {

class RunJournal {
 public:
  // Reads the runs already in `path` (none where it does not exist). A last line cut short (the
  // program stopped while writing it) is dropped; any other line that is not a run throws, naming
  // the file and the line.
  explicit RunJournal(std::string path);

  // What decides a run: the engine's kind, every resolved parameter (numbers to the bit) but those
  // `scene` declares result-neutral (sim::Field::result_neutral: threads) and those it declares
  // added later while at their default (sim::Field::keyed_only_off_default: air_drag of the heap
  // and the drum, a JKR contact's jkr_stiffness), and the seed, as a 64-bit hash. With
  // `with_neutral`, the result-neutral ones too: the key journals written before 2026-12-24 hold.
  // Without `scene`, every parameter.
  static std::string key_of(const std::string& kind, const sim::ParameterSet& parameters, std::uint64_t seed,
                            const sim::Field* scene = nullptr, bool with_neutral = false);

  struct Run {
    std::map<std::string, double> responses;  // SI
    std::set<std::string> stand_ins;          // responses whose value stands in for a measurement (sim::TrialOutcome)
    std::string commit;                       // of the program that ran it ("" where not said)
  };
  // The run with this key, or null.
  const Run* find(const std::string& key) const;

  // Appends a finished run (and writes it to disk at once): `about` says what it was for a reader
  // (scene file, the calibrated values, the seed, the commit); only the key, the responses and
  // which of them are stand-ins are read back.
  void append(const std::string& key, nlohmann::json about, const std::map<std::string, double>& responses,
              const std::set<std::string>& stand_ins);
  // The commit written with each appended run.
  void set_commit(std::string commit) { commit_ = std::move(commit); }

  const std::string& path() const { return path_; }
  std::size_t size() const { return runs_.size(); }
  std::size_t dropped_partial_lines() const { return dropped_; }

 private:
  std::string path_;
  std::map<std::string, Run> runs_;
  std::size_t dropped_ = 0;
  std::string commit_;
  std::ofstream out_;
};

}  // namespace ptdoe::doe
