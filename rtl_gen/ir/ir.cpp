// The IR's nodes and graph: builders, naming and checks (ir.hpp). Format rules: formats.cpp.
#include "rtl_gen/ir/ir.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mppi::rtl {
namespace {

bool same_format(Format a, Format b) { return a == b; }

void require_same(const char* op, Format a, Format b) {
  if (!same_format(a, b)) {
    throw std::logic_error(std::string(op) + ": operand formats differ (" + a.str() + " vs " + b.str() + ")");
  }
}

void require_word(const char* op, Format a) {
  if (a.is_signed || a.f != 0) {
    throw std::logic_error(std::string(op) + ": bit operations need an unsigned integer word (f = 0), got " + a.str());
  }
}

std::string default_label(const Node& n) {
  if (n.op == Op::kInput || n.op == Op::kOutput) return n.port;
  return to_string(n.op);
}

}  // namespace

const char* to_string(Op op) {
  switch (op) {
    case Op::kInput: return "input";
    case Op::kConst: return "const";
    case Op::kAdd: return "add";
    case Op::kSub: return "sub";
    case Op::kAddSub: return "add_sub";
    case Op::kMul: return "mul";
    case Op::kNeg: return "neg";
    case Op::kResize: return "resize";
    case Op::kScalePow2: return "scale_pow2";
    case Op::kLt: return "lt";
    case Op::kLe: return "le";
    case Op::kSelect: return "select";
    case Op::kMin: return "min";
    case Op::kMax: return "max";
    case Op::kXor: return "xor";
    case Op::kShl: return "shl";
    case Op::kShr: return "shr";
    case Op::kOutput: return "output";
  }
  return "unknown";
}

int operand_count(Op op) {
  switch (op) {
    case Op::kInput:
    case Op::kConst: return 0;
    case Op::kNeg:
    case Op::kResize:
    case Op::kScalePow2:
    case Op::kShl:
    case Op::kShr:
    case Op::kOutput: return 1;
    case Op::kSelect:
    case Op::kAddSub: return 3;
    default: return 2;
  }
}

bool is_commutative(Op op) {
  return op == Op::kAdd || op == Op::kMul || op == Op::kMin || op == Op::kMax || op == Op::kXor;
}

// ---- Graph ------------------------------------------------------------------------------------

Format Graph::derive(const Node& n) const {
  const auto opnd = [&](int i) { return fmt(n.operands[static_cast<std::size_t>(i)]); };
  switch (n.op) {
    case Op::kInput:
      check_width("input", n.fmt);
      if (n.port.empty()) throw std::invalid_argument("input: empty port name");
      return n.fmt;
    case Op::kConst:
      check_width("const", n.fmt);
      if (!fits(n.value, n.fmt)) throw std::invalid_argument("const: raw value outside " + n.fmt.str());
      return n.fmt;
    case Op::kAdd: return add_format(opnd(0), opnd(1));
    case Op::kSub: return sub_format(opnd(0), opnd(1));
    case Op::kAddSub:
      if (!same_format(opnd(0), kBit)) throw std::logic_error("add_sub: condition is " + opnd(0).str() + ", not u1.0");
      return add_sub_format(opnd(1), opnd(2));
    case Op::kMul: return mul_format(opnd(0), opnd(1));
    case Op::kNeg: return neg_format(opnd(0));
    case Op::kResize:
      // hls::resize_raw's targets are 1..63 bits.
      if (n.fmt.w < 1 || n.fmt.w > 63) throw std::invalid_argument("resize: format " + n.fmt.str() + " outside 1..63 bits");
      return n.fmt;
    case Op::kScalePow2: return scale_pow2_format(opnd(0), n.amount);
    case Op::kLt:
    case Op::kLe: return kBit;
    case Op::kSelect:
      if (!same_format(opnd(0), kBit)) throw std::logic_error("select: condition is " + opnd(0).str() + ", not u1.0");
      require_same("select", opnd(1), opnd(2));
      return opnd(1);
    case Op::kMin:
    case Op::kMax:
      require_same(to_string(n.op), opnd(0), opnd(1));
      return opnd(0);
    case Op::kXor:
      require_word("bxor", opnd(0));
      require_same("bxor", opnd(0), opnd(1));
      return opnd(0);
    case Op::kShl:
    case Op::kShr:
      require_word(to_string(n.op), opnd(0));
      if (n.amount < 0) throw std::invalid_argument(std::string(to_string(n.op)) + ": negative shift " + std::to_string(n.amount));
      return opnd(0);
    case Op::kOutput:
      if (n.port.empty()) throw std::invalid_argument("output: empty port name");
      return opnd(0);
  }
  throw std::logic_error("derive: unknown op");
}

int Graph::append(Node n) {
  const int id = static_cast<int>(nodes_.size());
  if (static_cast<int>(n.operands.size()) != operand_count(n.op)) {
    throw std::logic_error(std::string(to_string(n.op)) + ": wrong operand count");
  }
  for (int o : n.operands) {
    if (o < 0 || o >= id) throw std::logic_error(std::string(to_string(n.op)) + ": operand " + std::to_string(o) + " does not exist");
    if (nodes_[static_cast<std::size_t>(o)].op == Op::kOutput) throw std::logic_error("an output has no users");
  }
  if (n.op == Op::kInput && find_input(n.port) >= 0) throw std::invalid_argument("input '" + n.port + "' exists");
  if (n.op == Op::kOutput && find_output(n.port) >= 0) throw std::invalid_argument("output '" + n.port + "' exists");
  n.fmt = derive(n);
  n.id = id;
  if (n.name.empty()) {
    for (const std::string& s : scopes_) n.name += s + ".";
    n.name += default_label(n);
  }
  if (n.op == Op::kInput) inputs_.push_back(id);
  if (n.op == Op::kOutput) outputs_.push_back(id);
  nodes_.push_back(std::move(n));
  return id;
}

int Graph::input(std::string port, Format fmt) {
  Node n;
  n.op = Op::kInput;
  n.port = std::move(port);
  n.fmt = fmt;
  return append(std::move(n));
}

int Graph::constant(i128 raw, Format fmt) {
  Node n;
  n.op = Op::kConst;
  n.value = raw;
  n.fmt = fmt;
  return append(std::move(n));
}

namespace {
Node make(Op op, std::vector<int> operands, int amount = 0) {
  Node n;
  n.op = op;
  n.operands = std::move(operands);
  n.amount = amount;
  return n;
}
}  // namespace

int Graph::add(int a, int b) { return append(make(Op::kAdd, {a, b})); }
int Graph::sub(int a, int b) { return append(make(Op::kSub, {a, b})); }
int Graph::add_sub(int cond, int a, int b) { return append(make(Op::kAddSub, {cond, a, b})); }
int Graph::mul(int a, int b) { return append(make(Op::kMul, {a, b})); }
int Graph::neg(int a) { return append(make(Op::kNeg, {a})); }
int Graph::resize(int a, Format out, Round r, Overflow o) {
  Node n = make(Op::kResize, {a});
  n.fmt = out;
  n.round = r;
  n.overflow = o;
  return append(std::move(n));
}
int Graph::scale_pow2(int a, int n) { return append(make(Op::kScalePow2, {a}, n)); }
int Graph::lt(int a, int b) { return append(make(Op::kLt, {a, b})); }
int Graph::le(int a, int b) { return append(make(Op::kLe, {a, b})); }
int Graph::select(int cond, int a, int b) { return append(make(Op::kSelect, {cond, a, b})); }
int Graph::min(int a, int b) { return append(make(Op::kMin, {a, b})); }
int Graph::max(int a, int b) { return append(make(Op::kMax, {a, b})); }
int Graph::bxor(int a, int b) { return append(make(Op::kXor, {a, b})); }
int Graph::shl(int a, int n) { return append(make(Op::kShl, {a}, n)); }
int Graph::shr(int a, int n) { return append(make(Op::kShr, {a}, n)); }
int Graph::output(std::string port, int a) {
  Node n = make(Op::kOutput, {a});
  n.port = std::move(port);
  return append(std::move(n));
}

int Graph::clone(const Node& proto, std::vector<int> operands) {
  Node n = proto;
  n.operands = std::move(operands);
  n.stage = -1;
  n.delay_ns = 0.0;
  return append(std::move(n));
}

int Graph::find_input(std::string_view port) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (node(inputs_[i]).port == port) return static_cast<int>(i);
  return -1;
}

int Graph::find_output(std::string_view port) const {
  for (std::size_t i = 0; i < outputs_.size(); ++i)
    if (node(outputs_[i]).port == port) return static_cast<int>(i);
  return -1;
}

std::size_t Graph::count(Op op) const {
  return static_cast<std::size_t>(std::count_if(nodes_.begin(), nodes_.end(), [op](const Node& n) { return n.op == op; }));
}

void Graph::push_scope(std::string_view scope) {
  std::string path;
  for (const std::string& s : scopes_) path += s + ".";
  path += scope;
  const int uses = entered_[path]++;
  scopes_.push_back(uses == 0 ? std::string(scope) : std::string(scope) + "_" + std::to_string(uses));
}

void Graph::pop_scope() {
  if (scopes_.empty()) throw std::logic_error("pop_scope: no scope");
  scopes_.pop_back();
}

void Graph::set_label(int id, std::string_view label) {
  std::string& name = nodes_.at(static_cast<std::size_t>(id)).name;
  const std::size_t dot = name.rfind('.');
  name = (dot == std::string::npos ? std::string() : name.substr(0, dot + 1)) + std::string(label);
}

std::string Graph::wire_name(int id) const {
  std::string s = node(id).name;
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
  return s + "_n" + std::to_string(id);
}

void Graph::set_schedule(int id, int stage, double delay_ns) {
  Node& n = nodes_.at(static_cast<std::size_t>(id));
  n.stage = stage;
  n.delay_ns = delay_ns;
}

void Graph::verify() const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const std::string where = "verify: node " + std::to_string(i) + " (" + to_string(n.op) + ")";
    if (n.id != static_cast<int>(i)) throw std::logic_error(where + ": id mismatch");
    if (static_cast<int>(n.operands.size()) != operand_count(n.op)) throw std::logic_error(where + ": operand count");
    for (int o : n.operands) {
      if (o < 0 || o >= n.id) throw std::logic_error(where + ": operand " + std::to_string(o) + " not earlier");
      if (nodes_[static_cast<std::size_t>(o)].op == Op::kOutput) throw std::logic_error(where + ": uses an output");
    }
    if (!(derive(n) == n.fmt)) throw std::logic_error(where + ": format " + n.fmt.str() + " is not the derived one");
  }
  std::size_t ins = 0, outs = 0;
  for (const Node& n : nodes_) {
    ins += n.op == Op::kInput;
    outs += n.op == Op::kOutput;
  }
  if (ins != inputs_.size() || outs != outputs_.size()) throw std::logic_error("verify: port lists out of date");
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (find_input(node(inputs_[i]).port) != static_cast<int>(i)) throw std::logic_error("verify: duplicate input port");
  for (std::size_t i = 0; i < outputs_.size(); ++i)
    if (find_output(node(outputs_[i]).port) != static_cast<int>(i)) throw std::logic_error("verify: duplicate output port");
}

}  // namespace mppi::rtl
