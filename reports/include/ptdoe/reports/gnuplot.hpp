#pragma once
// Talking to gnuplot safely: text from plans, tables and result files reaches a gnuplot script
// only as a string literal that gnuplot reads back verbatim, and gnuplot runs without a shell.

#include <filesystem>
#include <string>
#include <string_view>

namespace ptdoe::reports {

// `text` as a gnuplot string expression that gnuplot reads back unchanged. Single quotes, because
// gnuplot substitutes `backquoted` shell commands inside double-quoted strings (and expands
// backslash escapes there); inside single quotes nothing is special but the quote itself. A quote
// is joined in as "'" ('it'."'".'s'), since gnuplot 5.4 misreads two doubled quotes in a row. A
// control character (a newline would end the command) becomes a space. With a terminal in
// `noenhanced` mode the label is then drawn exactly as written.
std::string gnuplot_literal(std::string_view text);

// Runs `gnuplot SCRIPT` in `working_directory`, its output and errors going to `log`, as a child
// process started without a shell (no path or name is ever interpreted). Returns gnuplot's exit
// status; throws std::runtime_error when gnuplot cannot be started.
int run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& working_directory,
                const std::filesystem::path& log);

// A file-name-safe, bounded form of a label: letters and digits kept, everything else '_',
// at most 80 characters (a longer label ends in a hash of the whole, so two labels that share
// their first characters still get different names).
std::string file_slug(std::string_view text);

}  // namespace ptdoe::reports
