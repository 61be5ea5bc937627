#pragma once
// Exit codes of every fprm command (docs/commands.md, "Exit codes").

namespace fprm::exit_code {
inline constexpr int ok = 0;
inline constexpr int internal_error = 1;
inline constexpr int bad_input = 2;
inline constexpr int no_path = 3;
inline constexpr int not_admissible = 4;
inline constexpr int not_valid = 5;
inline constexpr int no_equilibrium = 6;

// plan, sweep: stopped by a signal; 128 + its number, the shell's convention.
inline constexpr int cancelled_by_sigint = 130;
inline constexpr int cancelled_by_sigterm = 143;
}  // namespace fprm::exit_code
