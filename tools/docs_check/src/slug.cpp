// Heading anchors as GitHub makes them (github-slugger's slug over the rendered heading text;
// docs/reliability.md#documentation).
#include "usvdocs/markdown.hpp"

#include <cctype>

namespace usv::docs {
namespace {

// One code point of UTF-8 at `text[i]`, advancing `i`; a stray byte is taken as itself.
char32_t next_code_point(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : 4;
  if (i + length > text.size()) length = 1;
  char32_t cp = length == 1   ? lead
                : length == 2 ? lead & 0x1F
                : length == 3 ? lead & 0x0F
                              : lead & 0x07;
  for (int k = 1; k < length; ++k) cp = (cp << 6) | (byte(i + k) & 0x3F);
  i += length;
  return cp;
}

void append_utf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Whether github-slugger keeps the code point: letters, marks, digits, connector punctuation,
// `-` and space. The non-ASCII ranges are the Unicode blocks of punctuation and symbols.
bool kept(char32_t cp) {
  if (cp < 0x80) return std::isalnum(static_cast<int>(cp)) || cp == '_' || cp == '-' || cp == ' ';
  if (cp < 0xC0) {
    // Latin-1 signs, but ª ² ³ µ ¹ º ¼ ½ ¾ are letters and numbers
    return cp == 0xAA || cp == 0xB2 || cp == 0xB3 || cp == 0xB5 || cp == 0xB9 || cp == 0xBA ||
           (cp >= 0xBC && cp <= 0xBE);
  }
  if (cp == 0xD7 || cp == 0xF7) return false;  // × ÷
  if (cp >= 0x2000 && cp <= 0x206F) return cp == 0x203F || cp == 0x2040 || cp == 0x2054;
  if ((cp >= 0x207A && cp <= 0x207E) || (cp >= 0x208A && cp <= 0x208E)) return false;  // ⁺ ₌
  if (cp >= 0x20A0 && cp <= 0x20CF) return false;                                      // currency
  if (cp >= 0x2190 && cp <= 0x2BFF) return false;    // arrows ... symbols
  if (cp >= 0x3000 && cp <= 0x303F) return false;    // CJK punctuation
  if (cp >= 0x1F000 && cp <= 0x1FAFF) return false;  // emoji, pictographs
  return true;
}

char32_t lowercase(char32_t cp) {
  if (cp >= 'A' && cp <= 'Z') return cp + 0x20;
  if (cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) return cp + 0x20;     // Latin-1 capitals
  if (cp >= 0x391 && cp <= 0x3A9 && cp != 0x3A2) return cp + 0x20;  // Greek capitals
  if (cp >= 0x410 && cp <= 0x42F) return cp + 0x20;                 // Cyrillic capitals
  return cp;
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::string github_slug(std::string_view rendered_text) {
  std::string slug;
  for (std::size_t i = 0; i < rendered_text.size();) {
    const char32_t cp = lowercase(next_code_point(rendered_text, i));
    if (!kept(cp)) continue;
    if (cp == ' ') {
      slug += '-';
    } else {
      append_utf8(slug, cp);
    }
  }
  return slug;
}

std::string rendered_heading(std::string_view md) {
  std::string out;
  for (std::size_t i = 0; i < md.size();) {
    const char c = md[i];
    if (c == '`') {
      // a code span: its content verbatim, up to a closing run of as many backticks
      std::size_t run = md.find_first_not_of('`', i);
      run = (run == std::string_view::npos ? md.size() : run) - i;
      const std::string fence(run, '`');
      const std::size_t close = md.find(fence, i + run);
      if (close == std::string_view::npos) {
        out.append(fence);
        i += run;
        continue;
      }
      out.append(md.substr(i + run, close - i - run));
      i = close + run;
    } else if (c == ']' && i + 1 < md.size() && md[i + 1] == '(') {
      // the end of a link's text: skip its destination
      const std::size_t close = md.find(')', i);
      i = close == std::string_view::npos ? md.size() : close + 1;
    } else if (c == '<') {
      const std::size_t close = md.find('>', i);
      i = close == std::string_view::npos ? md.size() : close + 1;
    } else if (c == '\\' && i + 1 < md.size() &&
               std::ispunct(static_cast<unsigned char>(md[i + 1]))) {
      out += md[i + 1];
      i += 2;
    } else if (c == '_' &&
               (i == 0 || i + 1 == md.size() || !word_char(md[i - 1]) || !word_char(md[i + 1]))) {
      ++i;  // an emphasis delimiter; an underscore within a word is text
    } else {
      if (c != '*' && c != '[' && !(c == '!' && i + 1 < md.size() && md[i + 1] == '[')) out += c;
      ++i;
    }
  }
  return out;
}

}  // namespace usv::docs
