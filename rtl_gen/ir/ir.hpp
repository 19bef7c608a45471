// The dataflow IR of rtl_gen/: one graph per datapath, from the trace down to the Verilog (in
// the style of XLS: passes, then scheduling, then emission, all on this one IR).
//
// SSA: node i's operands are nodes with smaller ids, so id order is a topological order. Every
// node has a result Format (hls::Format, but widths may reach kMaxWidth = 126 bits for the exact
// intermediates; values are evaluated in __int128).
//
// Exactness: Add, Sub, Mul, Neg are exact. Their result format is derived, never given: the
// fraction count is max(fa, fb) (Add, Sub) or fa + fb (Mul) or fa (Neg), and the width is the
// smallest that holds every value the operands' formats allow (signed iff the smallest such
// value is negative). Resize is the only node that rounds or saturates (exactly
// hls::resize_raw). ScalePow2 relabels the binary point (free). See FORMAT RULES in formats.cpp.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hls/fixed.hpp"

namespace mppi::rtl {

using i128 = __int128;
using u128 = unsigned __int128;
using hls::Format;
using hls::Overflow;
using hls::Round;

// Widest value the IR holds: products of two 63-bit operands, with room for one more add.
inline constexpr int kMaxWidth = 126;

enum class Op : uint8_t {
  kInput,      // port; attribute: port name
  kConst,      // attribute: raw value in fmt
  kAdd,        // a + b, exact
  kSub,        // a - b, exact
  kAddSub,     // operands (cond, a, b): cond ? a + b : a - b, exact; one adder whose b is inverted
               // by the condition (fuse_add_subtract), where a select of both would be two
  kMul,        // a * b, exact
  kNeg,        // -a, exact
  kResize,     // a rounded (Round) and range-limited (Overflow) into fmt: hls::resize_raw
  kScalePow2,  // a * 2^amount: same raw, f - amount (wiring)
  kLt,         // a < b, exact across formats; result ufix(1, 0)
  kLe,         // a <= b
  kSelect,     // operands (cond, a, b): cond ? a : b; a, b in one format, cond ufix(1, 0)
  kMin,        // operands in one format
  kMax,
  kXor,        // unsigned words (f = 0), one format
  kShl,        // logical shift of a word by `amount` bits, bits beyond the width dropped
  kShr,        // logical right shift by `amount`
  kOutput,     // port; attribute: port name; fmt = the operand's
};
const char* to_string(Op op);
int operand_count(Op op);
bool is_commutative(Op op);

struct Node {
  int id = -1;
  Op op = Op::kConst;
  std::vector<int> operands;
  Format fmt{};
  // Where it came from: the NameScope path and a label, "rollout.cordic_sincos_1.add" (labels
  // repeat; Graph::wire_name makes them unique).
  std::string name;

  // Attributes (only those of `op` are meaningful).
  i128 value = 0;                       // kConst: raw integer, within fmt
  int amount = 0;                       // kScalePow2: n; kShl, kShr: bit count
  Round round = Round::kTrunc;          // kResize
  Overflow overflow = Overflow::kWrap;  // kResize
  std::string port;                     // kInput, kOutput

  // Reserved for the scheduler: pipeline stage and combinational delay of this node.
  int stage = -1;
  double delay_ns = 0.0;
};

// std::invalid_argument unless 1 <= f.w <= kMaxWidth.
void check_width(const char* what, Format f);
// The raw range of a format of any width 1..kMaxWidth.
i128 min_raw(Format f);
i128 max_raw(Format f);
bool fits(i128 raw, Format f);
std::string raw_string(i128 raw);  // decimal
// The smallest format with fraction count f holding [lo, hi]: unsigned if lo >= 0.
Format format_for_range(i128 lo, i128 hi, int f);

// Result formats of the exact operations; std::invalid_argument when the result would exceed
// kMaxWidth bits or the fraction counts are more than 63 apart (as hls add/sub).
Format add_format(Format a, Format b);
Format sub_format(Format a, Format b);
Format add_sub_format(Format a, Format b);  // holds both a + b and a - b
Format mul_format(Format a, Format b);
Format neg_format(Format a);
Format scale_pow2_format(Format a, int n);
inline constexpr Format kBit = hls::ufix(1, 0);
// The sign of x 2^-fx - y 2^-fy, exact for any fraction counts: kLt and kLe across formats (the
// interpreter's rule, and the one node_plan decides comparisons by).
int compare_scaled(i128 x, int fx, i128 y, int fy);

class Graph {
 public:
  // Builders. Each checks its operands (std::logic_error for a format mismatch, as hls does;
  // std::invalid_argument for a bad width or shift) and returns the new node's id.
  int input(std::string port, Format fmt);
  int constant(i128 raw, Format fmt);
  int add(int a, int b);
  int sub(int a, int b);
  int add_sub(int cond, int a, int b);
  int mul(int a, int b);
  int neg(int a);
  int resize(int a, Format out, Round r, Overflow o);
  int scale_pow2(int a, int n);
  int lt(int a, int b);
  int le(int a, int b);
  int select(int cond, int a, int b);
  int min(int a, int b);
  int max(int a, int b);
  int bxor(int a, int b);
  int shl(int a, int n);
  int shr(int a, int n);
  int output(std::string port, int a);
  // A node like `proto` (op, attributes, name) on new operands, its format derived again; for
  // passes that rebuild a graph.
  int clone(const Node& proto, std::vector<int> operands);

  std::size_t size() const { return nodes_.size(); }
  const Node& node(int id) const { return nodes_.at(static_cast<std::size_t>(id)); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& inputs() const { return inputs_; }    // node ids, in creation order
  const std::vector<int>& outputs() const { return outputs_; }  // node ids, in creation order
  int find_input(std::string_view port) const;   // index into inputs(), or -1
  int find_output(std::string_view port) const;  // index into outputs(), or -1
  std::size_t count(Op op) const;

  // Naming. Scopes nest ("rollout" then "cordic_sincos"); re-entering a scope name under the
  // same parent numbers it ("cordic_sincos_1"). Use NameScope (trace_scope.hpp) rather than
  // these directly.
  void push_scope(std::string_view scope);
  void pop_scope();
  void set_label(int id, std::string_view label);  // replaces the label part of the name
  // A unique identifier for the emitter: the name with '.' as '_', then "_n<id>".
  std::string wire_name(int id) const;

  // For the scheduler.
  void set_schedule(int id, int stage, double delay_ns);

  // Checks the SSA order, operand counts and every derived format; std::logic_error otherwise.
  void verify() const;

 private:
  int append(Node n);
  Format derive(const Node& n) const;
  const Format& fmt(int id) const { return node(id).fmt; }

  std::vector<Node> nodes_;
  std::vector<int> inputs_, outputs_;
  std::vector<std::string> scopes_;   // the current path, one entry per level
  std::map<std::string, int> entered_;  // times each path was entered, for numbering
};

}  // namespace mppi::rtl
