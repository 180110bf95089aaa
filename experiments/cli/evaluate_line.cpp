#include "evaluate_line.hpp"

#include <cmath>

namespace imitate::cli {

namespace {

// The length of the UTF-8 sequence that the lead byte `c` starts (0: it starts none), and the
// range its second byte must lie in (RFC 3629: no overlong forms, no surrogates, <= U+10FFFF).
size_t utf8SequenceLength(unsigned char c, unsigned& lo, unsigned& hi) {
  lo = 0x80;
  hi = 0xBF;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return 2;
  if (c == 0xE0) {
    lo = 0xA0;
    return 3;
  }
  if (c == 0xED) {
    hi = 0x9F;
    return 3;
  }
  if (c >= 0xE1 && c <= 0xEF) return 3;
  if (c == 0xF0) {
    lo = 0x90;
    return 4;
  }
  if (c == 0xF4) {
    hi = 0x8F;
    return 4;
  }
  if (c >= 0xF1 && c <= 0xF3) return 4;
  return 0;
}

nlohmann::json failure(const nlohmann::json& id, long seq, const std::string& why) {
  return {{"id", id}, {"line", seq}, {"error", why}};
}

}  // namespace

std::string printableUtf8(const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    unsigned lo = 0, hi = 0;
    const size_t len = utf8SequenceLength(c, lo, hi);
    bool ok = len > 0 && i + len <= text.size();
    for (size_t k = 1; ok && k < len; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
    }
    if (ok) {
      out.append(text, i, len);
      i += len;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
      ++i;
    }
  }
  return out;
}

std::string answerText(const nlohmann::json& answer) {
  return answer.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

EvaluateRequest parseEvaluateLine(const std::string& line, long seq, int parameter_count,
                                  int components, int dim) {
  EvaluateRequest req;
  nlohmann::json in;
  try {
    in = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    req.error = failure(nullptr, seq, "malformed JSON: " + printableUtf8(e.what()));
    return req;
  }
  nlohmann::json params;
  if (in.is_array()) {
    params = in;
  } else if (in.is_object()) {
    if (in.contains("id")) req.id = in["id"];
    if (!in.contains("params")) {
      req.error = failure(req.id, seq, "missing field 'params'");
      return req;
    }
    params = in["params"];
  } else {
    req.error = failure(nullptr, seq, "expected {\"id\": ..., \"params\": [...]} or an array");
    return req;
  }
  if (!params.is_array()) {
    req.error = failure(req.id, seq, "'params' must be an array of numbers");
    return req;
  }
  if (static_cast<long>(params.size()) != parameter_count) {
    req.error = failure(req.id, seq,
                        "wrong parameter count: expected " + std::to_string(parameter_count) +
                            " (K x n = " + std::to_string(components) + " x " +
                            std::to_string(dim) + "), got " + std::to_string(params.size()));
    return req;
  }
  req.params.resize(parameter_count);
  for (int i = 0; i < parameter_count; ++i) {
    if (!params[i].is_number()) {
      req.error = failure(req.id, seq, "params[" + std::to_string(i) + "] is not a number");
      return req;
    }
    req.params[i] = params[i].get<double>();
    if (!std::isfinite(req.params[i])) {
      req.error = failure(req.id, seq, "params[" + std::to_string(i) + "] is not finite");
      return req;
    }
  }
  return req;
}

}  // namespace imitate::cli
