#pragma once
/// \file command_template.hpp
/// An external reconstructor given as a command template such as
/// `'myrecon --quiet {in} {out}.ply'`, turned into an argv with no shell in between.
///
/// Splitting: the template is split into words ONCE, like a POSIX shell splits a simple
/// command: blanks separate words; '…' quotes literally; "…" quotes with \" \\ \$ \` escapes;
/// a backslash outside quotes escapes the next character. No expansion of any kind ($VAR,
/// globs, ~, pipes, redirections: `|`, `;`, `>` are ordinary characters). The placeholders are
/// then substituted INSIDE the words, so a path with spaces, quotes or `;` stays one argv
/// element and can never inject a command. Someone who wants a pipeline writes
/// `sh -c 'mytool < "$1" > "$2"' sh {in} {out}` explicitly.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace isopeel::audit {

/// A parsed template: words with placeholders still in them, and the mesh extension.
struct CommandTemplate {
  std::string text;                ///< the template as given (also the reconstructor's name)
  std::vector<std::string> words;  ///< after shell-like splitting, placeholders kept
  std::string output_extension;    ///< ".off" unless the template writes `{out}.EXT`
  bool writes_extension = false;   ///< whether `{out}` is followed by `.EXT` in the template
};

/// Splits `text` as described above. `{in}` and `{out}` must each occur at least once.
/// `{out}.EXT` (EXT alphanumeric, e.g. `{out}.ply`) sets the output extension; `{out}` alone
/// means `.off`. \throws InputError (naming the template) on an unterminated quote, a
/// trailing backslash, an empty template or a missing placeholder. Complexity: O(length).
[[nodiscard]] CommandTemplate parse_command_template(std::string_view text);

/// The argv for one run: `{in}` replaced by `input` and `{out}` by `output` without its
/// extension when the template writes `{out}.EXT`, or by `output` itself otherwise.
/// \pre `output` has the extension `templ.output_extension`.
[[nodiscard]] std::vector<std::string> instantiate(const CommandTemplate& templ,
                                                   const std::filesystem::path& input,
                                                   const std::filesystem::path& output);

}  // namespace isopeel::audit
