#include "pogo/dds/raw_key.hpp"

#include <fastrtps/utils/md5.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

namespace pogo::dds {

using pogo::proto::Errc;
using pogo::proto::make_error;

KeyLayout KeyLayout::leading_integer(std::uint32_t size_bytes) {
  if (size_bytes != 1 && size_bytes != 2 && size_bytes != 4 && size_bytes != 8) {
    throw std::invalid_argument("KeyLayout size_bytes: must be 1, 2, 4 or 8, got " + std::to_string(size_bytes));
  }
  return {Kind::kLeadingInteger, size_bytes, 0};
}

namespace {

// ---- IDL: just enough of the grammar to find one struct's members and their annotations ----

std::string strip_comments_and_directives(std::string_view idl) {
  std::string out;
  out.reserve(idl.size());
  bool line_start = true;
  for (std::size_t i = 0; i < idl.size();) {
    if (idl.compare(i, 2, "//") == 0 || (line_start && idl[i] == '#')) {
      while (i < idl.size() && idl[i] != '\n') ++i;
      continue;
    }
    if (idl.compare(i, 2, "/*") == 0) {
      const std::size_t end = idl.find("*/", i + 2);
      i = end == std::string_view::npos ? idl.size() : end + 2;
      out += ' ';
      continue;
    }
    const char c = idl[i++];
    if (c == '\n') line_start = true;
    else if (!std::isspace(static_cast<unsigned char>(c))) line_start = false;
    out += c;
  }
  return out;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) {
      ++i;
    } else if (std::isalnum(c) || c == '_') {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      tokens.emplace_back(text.substr(i, j - i));
      i = j;
    } else if (text.compare(i, 2, "::") == 0) {
      tokens.emplace_back("::");
      i += 2;
    } else {
      tokens.emplace_back(1, text[i++]);
    }
  }
  return tokens;
}

struct Member {
  bool key = false;
  std::vector<std::string> type;  ///< type tokens, e.g. {"unsigned", "short"} or {"string", "<", "64", ">"}
  bool array = false;
};

// A member declaration's tokens (without the ';'): annotations, type, declarator, array dimensions.
Member parse_member(const std::vector<std::string>& t) {
  Member m;
  std::size_t i = 0;
  while (i < t.size() && t[i] == "@") {
    const std::string name = i + 1 < t.size() ? t[i + 1] : "";
    i += 2;
    std::string argument;
    if (i < t.size() && t[i] == "(") {
      for (++i; i < t.size() && t[i] != ")"; ++i) argument += t[i];
      ++i;
    }
    if ((name == "key" || name == "Key") && argument != "FALSE" && argument != "false") m.key = true;
  }
  std::size_t end = t.size();
  const auto bracket = std::find(t.begin() + static_cast<std::ptrdiff_t>(i), t.end(), "[");
  if (bracket != t.end()) {
    m.array = true;
    end = static_cast<std::size_t>(bracket - t.begin());
  }
  if (end > i) --end;  // the declarator's name
  m.type.assign(t.begin() + static_cast<std::ptrdiff_t>(i), t.begin() + static_cast<std::ptrdiff_t>(end));
  return m;
}

std::string joined(const std::vector<std::string>& tokens) {
  std::string s;
  for (const auto& t : tokens) {
    if (!s.empty() && t != "<" && t != ">" && s.back() != '<') s += ' ';
    s += t;
  }
  return s;
}

pogo::proto::Result<KeyLayout> layout_of_key_type(const std::vector<std::string>& type) {
  const std::string name = joined(type);
  static const std::pair<const char*, std::uint32_t> kIntegers[] = {
      {"boolean", 1}, {"octet", 1},  {"char", 1},  {"int8", 1},  {"uint8", 1},
      {"short", 2},   {"unsigned short", 2},       {"int16", 2}, {"uint16", 2},
      {"long", 4},    {"unsigned long", 4},        {"int32", 4}, {"uint32", 4}, {"float", 4},
      {"long long", 8}, {"unsigned long long", 8}, {"int64", 8}, {"uint64", 8}, {"double", 8}};
  for (const auto& [n, size] : kIntegers) {
    if (name == n) return KeyLayout::leading_integer(size);
  }
  if (name == "string") return KeyLayout::leading_string(0);
  if (type.size() == 4 && type[0] == "string" && type[1] == "<" && type[3] == ">") {
    const std::string& digits = type[2];
    if (!digits.empty() && digits.size() <= 9 &&
        digits.find_first_not_of("0123456789") == std::string::npos && std::stoul(digits) > 0) {
      return KeyLayout::leading_string(static_cast<std::uint32_t>(std::stoul(digits)));
    }
  }
  return make_error(Errc::kBadValue, "key member of type '" + name + "' is not supported (an integer or a string)");
}

std::string last_component(std::string_view scoped) {
  const std::size_t at = scoped.rfind("::");
  return std::string(at == std::string_view::npos ? scoped : scoped.substr(at + 2));
}

std::string without_leading_scope(std::string_view scoped) {
  return std::string(scoped.substr(0, 2) == "::" ? scoped.substr(2) : scoped);
}

// ---- CDR ----

bool little_endian_encapsulation(std::span<const std::uint8_t> cdr, bool& little) {
  if (cdr[0] != 0x00 || cdr[1] > 0x01) return false;  // CDR_BE (0x0000) or CDR_LE (0x0001) only
  little = cdr[1] == 0x01;
  return true;
}

std::uint32_t read_u32(const std::uint8_t* p, bool little) {
  return little ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24)
                : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[0]} << 24);
}

}  // namespace

pogo::proto::Result<KeyLayout> key_layout_from_idl(std::string_view idl, std::string_view type_name) {
  const std::vector<std::string> t = tokenize(strip_comments_and_directives(idl));
  const bool scoped = type_name.find("::") != std::string_view::npos;
  const std::string wanted = scoped ? without_leading_scope(type_name) : std::string(type_name);
  const std::string what = "struct '" + std::string(type_name) + "'";

  std::vector<std::string> scope;  // module names; "" for other braces
  std::optional<std::vector<Member>> found;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == "module" && i + 2 < t.size() && t[i + 2] == "{") {
      scope.push_back(t[i + 1]);
      i += 2;
      continue;
    }
    if (t[i] == "{") {
      scope.emplace_back();
      continue;
    }
    if (t[i] == "}") {
      if (!scope.empty()) scope.pop_back();
      continue;
    }
    if (t[i] != "struct" || i + 2 >= t.size() || (t[i + 2] != "{" && t[i + 2] != ":")) continue;
    std::string full;
    for (const auto& s : scope) {
      if (!s.empty()) full += s + "::";
    }
    full += t[i + 1];
    if (scoped ? full != wanted : t[i + 1] != wanted) continue;
    if (found) return make_error(Errc::kBadValue, what + " is defined more than once in the IDL");
    if (t[i + 2] == ":") return make_error(Errc::kBadValue, what + " derives from another struct (unsupported key layout)");
    std::vector<Member> members;
    std::vector<std::string> declaration;
    int depth = 0;
    std::size_t j = i + 3;
    for (; j < t.size(); ++j) {
      if (t[j] == "{") ++depth;
      if (t[j] == "}" && depth-- == 0) break;
      if (t[j] == ";" && depth == 0) {
        members.push_back(parse_member(declaration));
        declaration.clear();
      } else {
        declaration.push_back(t[j]);
      }
    }
    if (j == t.size()) return make_error(Errc::kBadValue, what + " is not closed in the IDL");
    found = std::move(members);
    i = j;
  }
  if (!found) {
    return make_error(Errc::kBadValue, what + " is not defined in the IDL" +
                                           (scoped ? "" : " (looked for '" + last_component(type_name) + "')"));
  }
  std::size_t keys = 0;
  for (const auto& m : *found) keys += m.key ? 1 : 0;
  if (keys == 0) return KeyLayout::none();
  const Member& first = found->front();
  if (keys > 1 || !first.key) {
    return make_error(Errc::kBadValue, what + ": only a single leading @key member is supported");
  }
  if (first.array) return make_error(Errc::kBadValue, what + ": an array key member is not supported");
  return layout_of_key_type(first.type);
}

pogo::proto::Result<LeadingString> leading_string(std::span<const std::uint8_t> cdr) {
  if (cdr.size() < 4) return make_error(Errc::kTruncated, "shorter than the encapsulation header");
  bool little = true;
  if (!little_endian_encapsulation(cdr, little)) return make_error(Errc::kBadValue, "encapsulation is neither CDR_BE nor CDR_LE");
  const std::span<const std::uint8_t> body = cdr.subspan(4);
  if (body.size() < 4) return make_error(Errc::kTruncated, "the sample ends inside its first string's length");
  const std::uint32_t length = read_u32(body.data(), little);  // with the terminating NUL
  if (length > body.size() - 4) return make_error(Errc::kTruncated, "the sample ends inside its first string");
  // The typed reader keeps the characters before the first NUL.
  const auto* chars = reinterpret_cast<const char*>(body.data() + 4);
  return LeadingString{std::string_view(chars, length == 0 ? 0 : ::strnlen(chars, length)), little};
}

pogo::proto::Result<KeyHash> key_hash(const KeyLayout& layout, std::span<const std::uint8_t> cdr, bool force_md5) {
  if (layout.kind == KeyLayout::Kind::kNone || layout.kind == KeyLayout::Kind::kOpaque) {
    return make_error(Errc::kBadValue, "key hash: the layout names no key member");
  }
  if (cdr.size() < 4) return make_error(Errc::kTruncated, "key hash: shorter than the encapsulation header");
  bool little = true;
  if (!little_endian_encapsulation(cdr, little)) {
    return make_error(Errc::kBadValue, "key hash: encapsulation is neither CDR_BE nor CDR_LE");
  }
  const std::span<const std::uint8_t> body = cdr.subspan(4);

  // The key serialized big-endian, as the generated serializeKey writes it.
  std::vector<std::uint8_t> key;
  std::size_t max_key_bytes = 0;
  if (layout.kind == KeyLayout::Kind::kLeadingInteger) {
    if (body.size() < layout.size_bytes) return make_error(Errc::kTruncated, "key hash: the sample ends inside its key");
    key.assign(body.begin(), body.begin() + layout.size_bytes);
    if (little) std::reverse(key.begin(), key.end());
    max_key_bytes = layout.size_bytes;
  } else {
    const std::uint32_t bound = layout.string_bound == 0 ? kUnboundedStringKeyBound : layout.string_bound;
    const auto text = leading_string(cdr);
    if (!text) return make_error(text.error().code, "key hash: " + text.error().message);
    // serializeKey writes c_str(): the characters before the first NUL.
    const std::size_t n = text->chars.size();
    if (n > bound) return make_error(Errc::kBadValue, "key hash: key string longer than its bound " + std::to_string(bound));
    const auto with_nul = static_cast<std::uint32_t>(n + 1);
    key = {static_cast<std::uint8_t>(with_nul >> 24), static_cast<std::uint8_t>(with_nul >> 16),
           static_cast<std::uint8_t>(with_nul >> 8), static_cast<std::uint8_t>(with_nul)};
    key.insert(key.end(), body.begin() + 4, body.begin() + 4 + static_cast<std::ptrdiff_t>(n));
    key.push_back(0);
    max_key_bytes = 4 + std::size_t{bound} + 1;
  }

  KeyHash hash{};
  if (force_md5 || max_key_bytes > hash.size()) {
    MD5 md5;
    md5.init();
    md5.update(key.data(), static_cast<MD5::size_type>(key.size()));
    md5.finalize();
    std::memcpy(hash.data(), md5.digest, hash.size());
  } else {
    // Short keys are the hash itself, zero-padded (the generated type's key buffer starts zeroed).
    std::memcpy(hash.data(), key.data(), key.size());
  }
  return hash;
}

}  // namespace pogo::dds
