#include "equivalence_harness.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "equivalence_support.h"
#include "test_support.h"

namespace vkp::test {

namespace {

std::string hex(uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%llx", static_cast<unsigned long long>(v));
  return s;
}

// One element of an output as an integer (its bits for floats) and as text.
uint64_t bits_at(const uint8_t* p, Element e) {
  switch (e) {
    case Element::kU8: return *p;
    case Element::kU16: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    default: { uint32_t v; std::memcpy(&v, p, 4); return v; }
  }
}

std::string text_of(uint64_t bits, Element e) {
  std::ostringstream os;
  switch (e) {
    case Element::kI32: os << static_cast<int32_t>(static_cast<uint32_t>(bits)); break;
    case Element::kF32: {
      char s[32];
      std::snprintf(s, sizeof s, "%.9g", std::bit_cast<float>(static_cast<uint32_t>(bits)));
      os << s << " (" << hex(bits) << ")";
      break;
    }
    default: os << bits << " (" << hex(bits) << ")";
  }
  return os.str();
}

}  // namespace

bool Tolerance::agree(float want, float got) const {
  if (std::bit_cast<uint32_t>(want) == std::bit_cast<uint32_t>(got)) return true;
  if (std::isnan(want) || std::isnan(got)) return any_nan_matches && std::isnan(want) && std::isnan(got);
  const double d = std::abs(static_cast<double>(got) - want);
  if (abs > 0 && d <= abs) return true;
  if (rel > 0 && d <= rel * std::max(1.0, std::abs(static_cast<double>(want)))) return true;
  if (ulps > 0 && want != 0 && std::isfinite(want)) {
    const float w = std::abs(want);
    if (d <= static_cast<double>(ulps) * (static_cast<double>(std::nextafter(w, INFINITY)) - w)) return true;
  }
  return false;
}

std::string Tolerance::describe() const {
  std::ostringstream os;
  os << "bits equal";
  if (abs > 0) os << " or |diff| <= " << abs;
  if (rel > 0) os << " or |diff| <= " << rel << " * max(1, |want|)";
  if (ulps > 0) os << " or within " << ulps << " ulp";
  if (any_nan_matches) os << " or both NaN";
  return os.str();
}

size_t element_bytes(Element e) {
  switch (e) {
    case Element::kU8: return 1;
    case Element::kU16: return 2;
    default: return 4;
  }
}

const Buffer& KernelBuffers::in(const std::string& name) const {
  for (const auto& [n, b] : inputs_)
    if (n == name) return *b;
  throw std::invalid_argument("no input named " + name);
}

Buffer& KernelBuffers::out(const std::string& name) {
  for (auto& [n, b] : outputs_)
    if (n == name) return *b;
  throw std::invalid_argument("no output named " + name);
}

const OutputSpec& KernelCase::spec(const std::string& name) const {
  return outputs.at(KernelRun::index_of(*this, name));
}

size_t KernelRun::index_of(const KernelCase& c, const std::string& name) {
  for (size_t i = 0; i < c.outputs.size(); ++i)
    if (c.outputs[i].name == name) return i;
  throw std::invalid_argument(c.kernel + ": no output named " + name);
}

KernelRun run_case(Backend& backend, const KernelCase& c, uint32_t fill) {
  KernelBuffers buffers;
  for (const InputSpec& in : c.inputs) {
    // Kernels reject empty buffers before they read them; a word keeps an empty input legal.
    auto b = backend.create_buffer(std::max<size_t>(in.bytes.size(), 4));
    if (!in.bytes.empty()) backend.upload(*b, in.bytes.data(), in.bytes.size());
    buffers.inputs_.emplace_back(in.name, std::move(b));
  }
  std::vector<std::unique_ptr<GuardedBuffer>> guarded;
  for (const OutputSpec& out : c.outputs) {
    auto g = std::make_unique<GuardedBuffer>(backend, out.bytes);
    g->fill_payload(fill);
    if (!out.initial.empty()) backend.upload(g->buffer(), out.initial.data(), std::min(out.initial.size(), out.bytes));
    buffers.outputs_.emplace_back(out.name, &g->buffer());
    guarded.push_back(std::move(g));
  }
  KernelRun run;
  run.backend = backend.device().name;
  for (int f = 0; f < c.frames; ++f) {
    Frame recording = backend.begin_frame();
    c.record(backend, buffers, f);
    run.times = recording.submit();
  }
  for (const auto& g : guarded) {
    run.outputs.push_back(g->download<uint8_t>());
    run.guard_intact.push_back(g->guard_intact());
  }
  return run;
}

KernelRun reference_run(const KernelCase& c, const std::string& label) {
  KernelRun run;
  run.backend = label;
  for (const OutputSpec& out : c.outputs) {
    run.outputs.emplace_back(out.bytes, 0);
    run.guard_intact.push_back(true);
  }
  return run;
}

testing::AssertionResult outputs_match(const KernelCase& c, const KernelRun& want, const KernelRun& got) {
  std::ostringstream failures;
  bool ok = true;
  for (size_t o = 0; o < c.outputs.size(); ++o) {
    const OutputSpec& spec = c.outputs[o];
    const std::string what = c.kernel + " " + spec.name + ", " + got.backend + " against " + want.backend;
    if (!got.guard_intact.at(o)) {
      ok = false;
      failures << "\n  " << what << ": written past its " << spec.bytes << " bytes (guard overwritten)";
    }
    const std::vector<uint8_t>& a = want.outputs.at(o);
    const std::vector<uint8_t>& b = got.outputs.at(o);
    if (a.size() != b.size()) {
      ok = false;
      failures << "\n  " << what << ": " << b.size() << " bytes against " << a.size();
      continue;
    }
    size_t record_bytes = 0;
    for (Element e : spec.record) record_bytes += element_bytes(e);
    if (record_bytes == 0 || a.size() % record_bytes != 0) {
      ok = false;
      failures << "\n  " << what << ": " << a.size() << " bytes are not whole records of " << record_bytes;
      continue;
    }
    size_t differing = 0, first = 0, first_field = 0;
    uint64_t first_want = 0, first_got = 0;
    double worst = 0;
    for (size_t at = 0, index = 0; at + record_bytes <= a.size(); at += record_bytes, ++index) {
      size_t offset = at;
      for (size_t field = 0; field < spec.record.size(); ++field) {
        const Element e = spec.record[field];
        const uint64_t wa = bits_at(&a[offset], e), ga = bits_at(&b[offset], e);
        offset += element_bytes(e);
        bool same = wa == ga;
        if (!same && e == Element::kF32) {
          const float fw = std::bit_cast<float>(static_cast<uint32_t>(wa)), fg = std::bit_cast<float>(static_cast<uint32_t>(ga));
          same = spec.tolerance.agree(fw, fg);
          const double d = std::abs(static_cast<double>(fg) - fw);
          worst = std::max(worst, std::isnan(d) ? INFINITY : d);
        } else if (!same) {
          worst = std::max(worst, std::abs(static_cast<double>(ga) - static_cast<double>(wa)));
        }
        if (!same && differing++ == 0) {
          first = index;
          first_field = field;
          first_want = wa;
          first_got = ga;
        }
      }
    }
    if (differing > 0) {
      ok = false;
      const Element e = spec.record[first_field];
      failures << "\n  " << what << ": " << differing << " of " << a.size() / record_bytes * spec.record.size()
               << " elements differ; first at index " << first;
      if (spec.record.size() > 1) failures << " field " << first_field;
      failures << ": want " << text_of(first_want, e) << ", got " << text_of(first_got, e) << "; largest |diff| "
               << worst << "; tolerance "
               << (e == Element::kF32 ? spec.tolerance.describe() : std::string("bit for bit"));
    }
  }
  if (ok) return testing::AssertionSuccess();
  return testing::AssertionFailure() << failures.str();
}

testing::AssertionResult outputs_identical(const KernelCase& c, const KernelRun& want, const KernelRun& got) {
  KernelCase exact = c;
  for (OutputSpec& o : exact.outputs) o.tolerance = Tolerance::exact();
  return outputs_match(exact, want, got);
}

Equivalence expect_equivalent(Backend& vulkan, const KernelCase& c) {
  KernelRun one = run_case(cpu_backend(kCpuThreadCounts[0]), c, kCpuFill);
  for (unsigned threads : kCpuThreadCounts) {
    if (threads == kCpuThreadCounts[0]) continue;
    // The other fill: a cell that only some thread counts write differs too.
    const KernelRun more = run_case(cpu_backend(threads), c, kVulkanFill);
    EXPECT_TRUE(outputs_identical(c, one, more)) << c.kernel << ": the CPU backend on " << threads
                                                 << " threads differs from one thread";
  }
  Equivalence e{std::move(one), run_case(vulkan, c, kVulkanFill)};
  for (size_t o = 0; o < c.outputs.size(); ++o)
    EXPECT_TRUE(e.cpu.guard_intact[o]) << c.kernel << " " << c.outputs[o].name << ": the CPU backend wrote past it";
  EXPECT_TRUE(outputs_match(c, e.cpu, e.vulkan));
  return e;
}

}  // namespace vkp::test
