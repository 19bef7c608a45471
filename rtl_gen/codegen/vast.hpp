// A small Verilog syntax tree in the style of XLS's VAST: expressions, statements, module items,
// ports and modules as plain values (copyable, no owning pointers), and one printer. The
// emitters (verilog_emitter.cpp for the datapaths, accel_*.cpp for the top level) build trees;
// the printer makes the text, and mutation/ edits the trees (mutation.hpp).
//
// The printer adds no parentheses and no line breaks of its own: a parenthesis is a Paren node
// and a break a node's `break_indent`, so that the tree says exactly what is printed. A node may
// carry a Mark (role + target) set by its emitter, e.g. the IR node behind a datapath wire or
// "valid", "address", "constant" in the top level, which is how mutation finds its sites.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace mppi::rtl::vast {

using u128 = unsigned __int128;

// What an emitter says about a node, for tools that walk the tree (mutation/). Empty: nothing.
struct Mark {
  std::string role;    // e.g. "node" (a datapath IR node's wire), "valid", "address", "constant"
  std::string target;  // the name the role is about (a wire, a memory, a constant's meaning)
  std::string op;      // a datapath node's IR op ("add", "resize", ...)
  int stage = -1;      // a datapath node's pipeline stage; an "accumulator": the width a width mutant narrows it to
  bool empty() const { return role.empty(); }
};

enum class ExprKind : std::uint8_t {
  kRef,        // text: an identifier
  kLiteral,    // width'[s]<base><digits of value>: 8'sh1f, 6'd32, 1'b0
  kNumber,     // an unsized decimal: 3
  kString,     // "text"
  kUnary,      // text args[0]: -x, !x
  kBinary,     // args[0] text args[1]
  kTernary,    // args[0] ? args[1] : args[2]
  kConcat,     // {args...}
  kReplicate,  // {width{args[0]}}
  kIndex,      // args[0][args[1]]
  kSlice,      // args[0][width:lo]
  kCast,       // width'(args[0])
  kSigned,     // $signed(args[0])
  kParen,      // (args[0])
};

struct Expr {
  ExprKind kind = ExprKind::kNumber;
  std::string text;    // identifier, operator or string
  int width = 0;       // literal and cast width, replicate count, slice msb
  int lo = 0;          // slice lsb
  u128 value = 0;      // literal bits (the low `width` are printed), number
  char base = 'h';     // literal base: 'h', 'd' or 'b'
  bool is_signed = false;  // literal: 's
  std::vector<Expr> args;
  // >= 0: printed on a new line indented by this many spaces instead of after one space (a
  // ternary's branches, an instance's connections, a localparam's entries).
  int break_indent = -1;
  Mark mark;

  Expr& with_mark(Mark m) & {
    mark = std::move(m);
    return *this;
  }
  Expr&& with_mark(Mark m) && {
    mark = std::move(m);
    return std::move(*this);
  }
  Expr&& broken(int indent) && {
    break_indent = indent;
    return std::move(*this);
  }
  bool is_ref(const std::string& name) const { return kind == ExprKind::kRef && text == name; }
};

// Builders.
Expr ref(std::string name);
Expr literal(int width, u128 value, char base = 'h', bool is_signed = false);
inline Expr hex(int width, u128 value) { return literal(width, value, 'h'); }
inline Expr dec(int width, u128 value) { return literal(width, value, 'd'); }
inline Expr bit(bool v) { return literal(1, v ? 1 : 0, 'b'); }
Expr number(long long v);
Expr string_literal(std::string s);
Expr unary(std::string op, Expr a);
Expr binary(Expr a, std::string op, Expr b);
Expr ternary(Expr cond, Expr a, Expr b);
Expr concat(std::vector<Expr> parts);
Expr replicate(int count, Expr a);
Expr index(Expr a, Expr i);
inline Expr index(Expr a, long long i) { return index(std::move(a), number(i)); }
Expr slice(Expr a, int msb, int lsb);
Expr cast(int width, Expr a);
Expr signed_(Expr a);
Expr paren(Expr a);
// Common shapes: a == b, a && b, ...
inline Expr eq(Expr a, Expr b) { return binary(std::move(a), "==", std::move(b)); }
inline Expr land(Expr a, Expr b) { return binary(std::move(a), "&&", std::move(b)); }
inline Expr lt(Expr a, Expr b) { return binary(std::move(a), "<", std::move(b)); }
inline Expr add(Expr a, Expr b) { return binary(std::move(a), "+", std::move(b)); }

// ---- statements (inside always blocks) ------------------------------------------------------

enum class StmtKind : std::uint8_t {
  kAssign,  // lhs <= rhs (nonblocking)
  kIf,      // if (cond) body [else else_body]
  kCase,    // case (cond) items endcase
  kFor,     // for (int var = init; cond; var = step) body
  kBlock,   // begin body end (a one-statement body printed as a block)
  kAssert,  // assert (cond);  // comment: an immediate assertion (the comment says what fails)
};

struct Stmt;
struct CaseItem;

struct Stmt {
  StmtKind kind = StmtKind::kAssign;
  Expr lhs, rhs;   // assign; for: rhs = init, lhs = step
  Expr cond;       // if, case (subject), for (condition)
  std::string var;  // for: the loop variable (declared int)
  // A body of one statement is printed on the header's line; of more, as begin ... end.
  std::vector<Stmt> body, else_body;
  std::vector<CaseItem> items;  // case
  std::string comment;          // printed after the statement: `  // comment`
  bool same_line = false;       // printed after the previous statement on its line
  int stage = 0;                // the kernel stage it serves (0: the enclosing one's)
  Mark mark;

  Stmt&& with_stage(int s) && {
    stage = s;
    return std::move(*this);
  }
  Stmt&& with_mark(Mark m) && {
    mark = std::move(m);
    return std::move(*this);
  }
  Stmt&& with_comment(std::string c) && {
    comment = std::move(c);
    return std::move(*this);
  }
  Stmt&& on_same_line() && {
    same_line = true;
    return std::move(*this);
  }
};

struct CaseItem {
  std::vector<Expr> labels;  // empty: default
  std::vector<Stmt> body;
  int stage = 0;
};

Stmt assign(Expr lhs, Expr rhs);
Stmt if_(Expr cond, std::vector<Stmt> then_body, std::vector<Stmt> else_body = {});
Stmt case_(Expr subject, std::vector<CaseItem> items);
Stmt for_(std::string var, Expr init, Expr cond, Expr step, std::vector<Stmt> body);
Stmt block(std::vector<Stmt> body);
// An immediate assertion, `message` its trailing comment (one line). No action block: Yosys
// (read_verilog -formal) does not parse `else $error(...)`; simulators name the file and line.
Stmt assert_(Expr cond, std::string message);

// ---- module items ----------------------------------------------------------------------------

// [msb:lsb]
struct Range {
  int msb = 0, lsb = 0;
};
inline Range bits(int width) { return {width - 1, 0}; }

enum class NetKind : std::uint8_t { kWire, kReg };

struct Declarator {
  std::string name;
  std::vector<int> dims;       // array dimensions [0:d-1]...
  std::optional<Expr> init;    // wire x = init
};

struct Connection {
  std::string port;
  Expr expr;
  bool break_before = false;  // on a new line (indented by the item's indent + 2)
};

struct LocalparamEntry {
  std::string name;
  Expr value;
  bool break_before = false;  // on a new line, aligned with the first entry
};

enum class ItemKind : std::uint8_t {
  kComment,     // text: `// text` ("" gives `//`)
  kBlank,       // an empty line
  kDirective,   // text printed as is at column 0 (`default_nettype none)
  kPragma,      // text: `/* text */`, then `  // comment` if any
  kDecl,        // net, is_signed, range, declarators, comment
  kAssign,      // assign lhs = rhs;  // comment
  kAlways,      // always @(posedge clock) body
  kInstance,    // module_name name (.port(expr), ...);
  kLocalparam,  // localparam [range] entries;
};

struct Item {
  ItemKind kind = ItemKind::kComment;
  std::string text;  // comment, directive, pragma; always: the clock; instance: the module
  std::string comment;
  // declarations
  NetKind net = NetKind::kWire;
  bool is_signed = false;
  std::optional<Range> range;
  std::vector<Declarator> decls;
  // assign
  Expr lhs, rhs;
  // always
  std::vector<Stmt> body;
  // instance
  std::string name;
  std::vector<Connection> connections;
  // localparam
  std::vector<LocalparamEntry> params;
  int stage = 0;  // the kernel stage it serves (0: none)
  Mark mark;
  std::string attribute;  // a declaration's `(* attribute *)`, printed on the line before it

  Item&& with_stage(int s) && {
    stage = s;
    return std::move(*this);
  }
  Item&& with_mark(Mark m) && {
    mark = std::move(m);
    return std::move(*this);
  }
  Item&& with_comment(std::string c) && {
    comment = std::move(c);
    return std::move(*this);
  }
  Item&& with_attribute(std::string a) && {
    attribute = std::move(a);
    return std::move(*this);
  }
};

Item comment(std::string text);
Item blank();
Item directive(std::string text);
Item pragma(std::string text, std::string comment = "");
// wire/reg [range] name [= init];
Item wire(std::string name, std::optional<Range> range = std::nullopt, std::optional<Expr> init = std::nullopt);
Item reg(std::string name, std::optional<Range> range = std::nullopt, std::vector<int> dims = {});
// One declaration of several names: wire [range] a, b;
Item wires(std::vector<std::string> names, std::optional<Range> range = std::nullopt);
Item regs(std::vector<std::string> names, std::optional<Range> range = std::nullopt);
Item continuous(Expr lhs, Expr rhs);
Item always_ff(std::string clock, std::vector<Stmt> body);
Item instance(std::string module, std::string name, std::vector<Connection> connections);
Item localparam(std::optional<Range> range, std::vector<LocalparamEntry> params);

// ---- ports and modules ------------------------------------------------------------------------

enum class Direction : std::uint8_t { kInput, kOutput };

struct Port {
  Direction dir = Direction::kInput;
  NetKind net = NetKind::kWire;
  std::optional<Range> range;
  std::string name;
  Mark mark;
};

struct Module {
  std::vector<Item> preamble;  // before `module` (comments, directives), printed at column 0
  std::string name;
  std::vector<Port> ports;
  std::vector<Item> items;      // printed indented by two spaces
  std::vector<Item> postamble;  // after `endmodule`
  int stage = 0;                // the kernel stage the whole module serves (0: per item)
};

// ---- printing ---------------------------------------------------------------------------------

std::string print(const Expr& e);
// The lines of one item at `indent` spaces, each without its newline.
std::vector<std::string> print_item(const Item& item, int indent);
// The module's text. item_lines, when given, gets each item's first line (0-based).
std::string print(const Module& m, std::vector<std::size_t>* item_lines = nullptr);

// ---- walking ----------------------------------------------------------------------------------

// Where a root expression (one not inside another) sits in its item.
enum class Slot : std::uint8_t {
  kDeclInit,     // wire x = <root>
  kAssignLhs,    // assign <root> = ...
  kAssignRhs,    // assign ... = <root>
  kLhs,          // <root> <= ... (a statement)
  kRhs,          // ... <= <root>
  kIfCond,       // if (<root>)
  kCaseSubject,  // case (<root>)
  kCaseLabel,    // <root>: ...
  kForInit,      // for (int v = <root>; ...)
  kForCond,      // for (...; <root>; ...)
  kForStep,      // for (...; v = <root>)
  kAssertCond,   // assert (<root>)
  kConnection,   // .port(<root>)
  kParam,        // localparam name = <root>
};

struct RootContext {
  Slot slot = Slot::kDeclInit;
  std::size_t index = 0;  // the root's number within the item, in walking order
  const Item* item = nullptr;
  const Declarator* decl = nullptr;        // kDeclInit
  const Connection* connection = nullptr;  // kConnection
  std::vector<const Stmt*> stmts;          // the enclosing statements, outermost first
  int stage = 0;  // the innermost nonzero stage of the statements, case items and item
  bool in_for() const;
};

// Every root expression of an item in a fixed order (declarators, assign lhs then rhs,
// statements in order: lhs, rhs; if condition, then, else; case subject, then each item's labels
// and body; for init, condition, step, body; connections; localparam values). A copy of the
// item gives every root the same index, which is how edits address them.
void for_each_root(const Item& item, const std::function<void(const Expr&, const RootContext&)>& f);
// The root with that index replaced.
void replace_root(Item& item, std::size_t index, Expr with);
// Every node of an expression in pre-order (a node before its operands), with its index.
void for_each_node(const Expr& root, const std::function<void(const Expr&, std::size_t)>& f);
// root with its node number `index` (for_each_node's) replaced.
Expr replace_node(Expr root, std::size_t index, Expr with);

}  // namespace mppi::rtl::vast
