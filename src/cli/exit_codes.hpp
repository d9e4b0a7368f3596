#pragma once
// The exit codes of chanfrac and chanfrac-mpi-campaign (README "Exit codes"; every --help ends with them).
namespace chanfrac::cli {

enum ExitCode : int {
  exit_ok = 0,         ///< answered, nothing rejected
  exit_rejected = 1,   ///< answered, with rejections (wells not designed, campaign points failed): listed
  exit_bad_input = 2,  ///< bad input: command line, file, field or value; the message names it
  exit_internal = 3,   ///< internal or environment error: I/O (disk full, stdout closed), MPI, a bug
  exit_caveats = 4,    ///< answered, with caveats: `design --clamp` read some well at the table's edge
};

/// The help pages' last paragraph.
inline constexpr const char* exit_codes_help =
    "Exit codes: 0 ok; 1 answered, with rejections (listed: wells not designed, campaign points failed); "
    "2 bad input (command line, file, field or value; the message names it); 3 internal or environment "
    "error (I/O such as a full disk or a closed standard output, MPI, a bug); 4 answered with caveats "
    "(design "
    "--clamp read a well at the table's edge; the affected numbers are marked).";

}  // namespace chanfrac::cli
