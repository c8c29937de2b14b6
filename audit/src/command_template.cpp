#include <cctype>

#include <isopeel/audit/command_template.hpp>
#include <isopeel/core/errors.hpp>

namespace isopeel::audit {

namespace {

constexpr std::string_view kIn = "{in}";
constexpr std::string_view kOut = "{out}";

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n';
}

std::vector<std::string> split_like_shell(std::string_view text) {
  const auto fail = [&](const char* why) {
    throw InputError("reconstructor command '" + std::string(text) + "': " + why);
  };
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (is_blank(c)) {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\'') {
      const auto end = text.find('\'', i + 1);
      if (end == std::string_view::npos) fail("unterminated single quote");
      word.append(text.substr(i + 1, end - i - 1));
      i = end;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (;; ++j) {
        if (j >= text.size()) fail("unterminated double quote");
        if (text[j] == '"') break;
        if (text[j] == '\\' && j + 1 < text.size() &&
            std::string_view("\"\\$`").find(text[j + 1]) != std::string_view::npos) {
          ++j;
        }
        word.push_back(text[j]);
      }
      i = j;
    } else if (c == '\\') {
      if (i + 1 >= text.size()) fail("trailing backslash");
      word.push_back(text[++i]);
    } else {
      word.push_back(c);
    }
  }
  if (in_word) words.push_back(std::move(word));
  if (words.empty()) fail("empty command");
  return words;
}

// One left-to-right pass, so that text substituted for one placeholder (a path that happens
// to contain "{out}") is never scanned again.
std::string substitute(const std::string& word, const std::string& in, const std::string& out) {
  std::string result;
  for (std::size_t i = 0; i < word.size();) {
    if (word.compare(i, kIn.size(), kIn) == 0) {
      result += in;
      i += kIn.size();
    } else if (word.compare(i, kOut.size(), kOut) == 0) {
      result += out;
      i += kOut.size();
    } else {
      result.push_back(word[i++]);
    }
  }
  return result;
}

}  // namespace

CommandTemplate parse_command_template(std::string_view text) {
  CommandTemplate templ;
  templ.text = std::string(text);
  templ.words = split_like_shell(text);
  bool has_in = false;
  bool has_out = false;
  templ.output_extension = ".off";
  for (const auto& w : templ.words) {
    has_in = has_in || w.find(kIn) != std::string::npos;
    for (auto at = w.find(kOut); at != std::string::npos; at = w.find(kOut, at + 1)) {
      has_out = true;
      std::size_t end = at + kOut.size();
      if (end < w.size() && w[end] == '.') {
        std::size_t e = end + 1;
        while (e < w.size() && std::isalnum(static_cast<unsigned char>(w[e]))) ++e;
        if (e > end + 1) {
          templ.output_extension = w.substr(end, e - end);
          templ.writes_extension = true;
        }
      }
    }
  }
  if (!has_in || !has_out) {
    throw InputError("reconstructor command '" + templ.text +
                     "': needs both {in} (points, .xyz) and {out} (mesh) placeholders");
  }
  return templ;
}

std::vector<std::string> instantiate(const CommandTemplate& templ,
                                     const std::filesystem::path& input,
                                     const std::filesystem::path& output) {
  auto out_text = output.string();
  if (templ.writes_extension) {
    out_text.resize(out_text.size() - templ.output_extension.size());
  }
  std::vector<std::string> argv;
  argv.reserve(templ.words.size());
  for (const auto& w : templ.words) argv.push_back(substitute(w, input.string(), out_text));
  return argv;
}

}  // namespace isopeel::audit
