#pragma once
// The progress of a long job counted in items (runs, figures): a bar redrawn in place with the
// elapsed time and an ETA on a terminal, else a plain line every 10% of the items or every 30 s.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "replan/core/deadline.hpp"

namespace replan {

class Progress {
 public:
  // out == nullptr or total == 0: silent. `unit` names the items ("runs", "figures").
  Progress(std::ostream* out, bool bar, std::int64_t total, std::string unit);
  // `done` items finished; final = the job ended (ends the bar's line).
  void update(std::int64_t done, bool final = false);

 private:
  std::ostream* out_;
  bool bar_;
  std::int64_t total_;
  std::string unit_;
  Stopwatch watch_;
  double last_ = 0.0;
};

}  // namespace replan
