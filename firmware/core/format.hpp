// Rules as text, without printf or the heap: the caller gives the buffer. The form is
//   forall i: (i=3) & (x1=2) & (y=4) -> r=0.173 (n=57)
// with neurons and inputs numbered from 1, levels and outputs from 0, and r the mean reward in real units
// (raw mean * scale) with `digits` decimals.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/premise.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/text_sink.hpp"

namespace vertebra::core {

struct FormatOptions {
  int digits = 3;        // decimals of r
  bool support = true;   // append " (n=...)"
};

template <class Cap>
std::size_t format_rule(const Premise<Cap>& p, const Stats& s, float scale, char* buffer, std::size_t size,
                        FormatOptions options = {}) {
  TextSink out(buffer, size);
  out.put("forall i: ");
  if (p.neuron != kNone) {
    out.put("(i=");
    out.put_unsigned(p.neuron + 1u);
    out.put(") & ");
  }
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    if (p.levels[k] == kNone) continue;
    out.put("(x");
    out.put_unsigned(static_cast<std::uint32_t>(k + 1));
    out.put('=');
    out.put_unsigned(p.levels[k]);
    out.put(") & ");
  }
  out.put("(y=");
  out.put_unsigned(p.output);
  out.put(") -> r=");
  out.put_fixed(s.n > 0 ? static_cast<double>(s.sum) * static_cast<double>(scale) / s.n : 0.0, options.digits);
  if (options.support) {
    out.put(" (n=");
    out.put_unsigned(s.n);
    out.put(')');
  }
  return out.needed();
}

}  // namespace vertebra::core
