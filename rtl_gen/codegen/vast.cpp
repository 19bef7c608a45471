// The Verilog syntax tree's builders, printer and walkers (vast.hpp).
#include "rtl_gen/codegen/vast.hpp"

#include <stdexcept>

namespace mppi::rtl::vast {

// ---- builders ---------------------------------------------------------------------------------

namespace {

Expr node(ExprKind k, std::string text, std::vector<Expr> args) {
  Expr e;
  e.kind = k;
  e.text = std::move(text);
  e.args = std::move(args);
  return e;
}

}  // namespace

Expr ref(std::string name) { return node(ExprKind::kRef, std::move(name), {}); }

Expr literal(int width, u128 value, char base, bool is_signed) {
  if (width < 1 || width > 128) throw std::invalid_argument("vast::literal: width " + std::to_string(width));
  if (base != 'h' && base != 'd' && base != 'b') throw std::invalid_argument("vast::literal: base");
  Expr e = node(ExprKind::kLiteral, "", {});
  e.width = width;
  e.value = width == 128 ? value : value & ((u128{1} << width) - 1);
  e.base = base;
  e.is_signed = is_signed;
  return e;
}

Expr number(long long v) {
  if (v < 0) throw std::invalid_argument("vast::number: negative");
  Expr e = node(ExprKind::kNumber, "", {});
  e.value = static_cast<u128>(v);
  return e;
}

Expr string_literal(std::string s) { return node(ExprKind::kString, std::move(s), {}); }
Expr unary(std::string op, Expr a) { return node(ExprKind::kUnary, std::move(op), {std::move(a)}); }
Expr binary(Expr a, std::string op, Expr b) { return node(ExprKind::kBinary, std::move(op), {std::move(a), std::move(b)}); }
Expr ternary(Expr c, Expr a, Expr b) { return node(ExprKind::kTernary, "", {std::move(c), std::move(a), std::move(b)}); }
Expr concat(std::vector<Expr> parts) { return node(ExprKind::kConcat, "", std::move(parts)); }
Expr replicate(int count, Expr a) {
  Expr e = node(ExprKind::kReplicate, "", {std::move(a)});
  e.width = count;
  return e;
}
Expr index(Expr a, Expr i) { return node(ExprKind::kIndex, "", {std::move(a), std::move(i)}); }
Expr slice(Expr a, int msb, int lsb) {
  Expr e = node(ExprKind::kSlice, "", {std::move(a)});
  e.width = msb;
  e.lo = lsb;
  return e;
}
Expr cast(int width, Expr a) {
  Expr e = node(ExprKind::kCast, "", {std::move(a)});
  e.width = width;
  return e;
}
Expr signed_(Expr a) { return node(ExprKind::kSigned, "", {std::move(a)}); }
Expr paren(Expr a) { return node(ExprKind::kParen, "", {std::move(a)}); }

Stmt assign(Expr lhs, Expr rhs) {
  Stmt s;
  s.kind = StmtKind::kAssign;
  s.lhs = std::move(lhs);
  s.rhs = std::move(rhs);
  return s;
}
Stmt if_(Expr cond, std::vector<Stmt> then_body, std::vector<Stmt> else_body) {
  Stmt s;
  s.kind = StmtKind::kIf;
  s.cond = std::move(cond);
  s.body = std::move(then_body);
  s.else_body = std::move(else_body);
  return s;
}
Stmt case_(Expr subject, std::vector<CaseItem> items) {
  Stmt s;
  s.kind = StmtKind::kCase;
  s.cond = std::move(subject);
  s.items = std::move(items);
  return s;
}
Stmt for_(std::string var, Expr init, Expr cond, Expr step, std::vector<Stmt> body) {
  Stmt s;
  s.kind = StmtKind::kFor;
  s.var = std::move(var);
  s.rhs = std::move(init);
  s.cond = std::move(cond);
  s.lhs = std::move(step);
  s.body = std::move(body);
  return s;
}
Stmt block(std::vector<Stmt> body) {
  Stmt s;
  s.kind = StmtKind::kBlock;
  s.body = std::move(body);
  return s;
}

Stmt assert_(Expr cond, std::string message) {
  if (message.find('\n') != std::string::npos)
    throw std::invalid_argument("vast: an assertion message of more than one line: " + message);
  Stmt s;
  s.kind = StmtKind::kAssert;
  s.cond = std::move(cond);
  s.comment = std::move(message);
  return s;
}

Item comment(std::string text) {
  Item i;
  i.kind = ItemKind::kComment;
  i.text = std::move(text);
  return i;
}
Item blank() {
  Item i;
  i.kind = ItemKind::kBlank;
  return i;
}
Item directive(std::string text) {
  Item i;
  i.kind = ItemKind::kDirective;
  i.text = std::move(text);
  return i;
}
Item pragma(std::string text, std::string c) {
  Item i;
  i.kind = ItemKind::kPragma;
  i.text = std::move(text);
  i.comment = std::move(c);
  return i;
}

namespace {

Item declaration(NetKind net, std::vector<std::string> names, std::optional<Range> range) {
  Item i;
  i.kind = ItemKind::kDecl;
  i.net = net;
  i.range = range;
  for (auto& n : names) i.decls.push_back(Declarator{std::move(n), {}, std::nullopt});
  return i;
}

}  // namespace

Item wire(std::string name, std::optional<Range> range, std::optional<Expr> init) {
  Item i = declaration(NetKind::kWire, {std::move(name)}, range);
  i.decls[0].init = std::move(init);
  return i;
}
Item reg(std::string name, std::optional<Range> range, std::vector<int> dims) {
  Item i = declaration(NetKind::kReg, {std::move(name)}, range);
  i.decls[0].dims = std::move(dims);
  return i;
}
Item wires(std::vector<std::string> names, std::optional<Range> range) {
  return declaration(NetKind::kWire, std::move(names), range);
}
Item regs(std::vector<std::string> names, std::optional<Range> range) {
  return declaration(NetKind::kReg, std::move(names), range);
}
Item continuous(Expr lhs, Expr rhs) {
  Item i;
  i.kind = ItemKind::kAssign;
  i.lhs = std::move(lhs);
  i.rhs = std::move(rhs);
  return i;
}
Item always_ff(std::string clock, std::vector<Stmt> body) {
  Item i;
  i.kind = ItemKind::kAlways;
  i.text = std::move(clock);
  i.body = std::move(body);
  return i;
}
Item instance(std::string module, std::string name, std::vector<Connection> connections) {
  Item i;
  i.kind = ItemKind::kInstance;
  i.text = std::move(module);
  i.name = std::move(name);
  i.connections = std::move(connections);
  return i;
}
Item localparam(std::optional<Range> range, std::vector<LocalparamEntry> params) {
  Item i;
  i.kind = ItemKind::kLocalparam;
  i.range = range;
  i.params = std::move(params);
  return i;
}

// ---- printing ---------------------------------------------------------------------------------

namespace {

std::string spaces(int n) { return std::string(static_cast<std::size_t>(n), ' '); }

std::string digits(u128 v, unsigned radix) {
  static const char d[] = "0123456789abcdef";
  std::string s;
  do {
    s.insert(s.begin(), d[static_cast<int>(v % radix)]);
    v /= radix;
  } while (v != 0);
  return s;
}

void print_expr(const Expr& e, std::string& out);

// The separator before an operand: one space, or a line break and its indent.
void sep(const Expr& e, std::string& out) {
  if (e.break_indent < 0) {
    out += ' ';
  } else {
    out += '\n';  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "\n" + string
    out += spaces(e.break_indent);
  }
}

void print_expr(const Expr& e, std::string& out) {
  switch (e.kind) {
    case ExprKind::kRef: out += e.text; return;
    case ExprKind::kLiteral:
      out += std::to_string(e.width);
      out += '\'';
      if (e.is_signed) out += 's';
      out += e.base;
      out += digits(e.value, e.base == 'h' ? 16 : e.base == 'd' ? 10 : 2);
      return;
    case ExprKind::kNumber: out += digits(e.value, 10); return;
    case ExprKind::kString: out += "\"" + e.text + "\""; return;
    case ExprKind::kUnary:
      out += e.text;
      print_expr(e.args[0], out);
      return;
    case ExprKind::kBinary:
      print_expr(e.args[0], out);
      out += ' ';
      out += e.text;
      sep(e.args[1], out);
      print_expr(e.args[1], out);
      return;
    case ExprKind::kTernary:
      print_expr(e.args[0], out);
      out += " ?";
      sep(e.args[1], out);
      print_expr(e.args[1], out);
      out += " :";
      sep(e.args[2], out);
      print_expr(e.args[2], out);
      return;
    case ExprKind::kConcat:
      out += '{';
      for (std::size_t i = 0; i < e.args.size(); ++i) {
        if (i > 0) {
          out += ',';
          sep(e.args[i], out);
        }
        print_expr(e.args[i], out);
      }
      out += '}';
      return;
    case ExprKind::kReplicate:
      out += "{" + std::to_string(e.width) + "{";
      print_expr(e.args[0], out);
      out += "}}";
      return;
    case ExprKind::kIndex:
      print_expr(e.args[0], out);
      out += '[';
      print_expr(e.args[1], out);
      out += ']';
      return;
    case ExprKind::kSlice:
      print_expr(e.args[0], out);
      out += "[" + std::to_string(e.width) + ":" + std::to_string(e.lo) + "]";
      return;
    case ExprKind::kCast:
      out += std::to_string(e.width) + "'(";
      print_expr(e.args[0], out);
      out += ')';
      return;
    case ExprKind::kSigned:
      out += "$signed(";
      print_expr(e.args[0], out);
      out += ')';
      return;
    case ExprKind::kParen:
      out += '(';
      print_expr(e.args[0], out);
      out += ')';
      return;
  }
  throw std::logic_error("vast::print: unknown expression kind");
}

std::string expr_text(const Expr& e) {
  std::string s;
  print_expr(e, s);
  return s;
}

std::string range_text(const std::optional<Range>& r) {
  if (!r) return "";
  std::string s = "[";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + string
  s += std::to_string(r->msb);
  s += ':';
  s += std::to_string(r->lsb);
  s += "] ";
  return s;
}

void trailing_comment(const std::string& c, std::string& out) {
  if (!c.empty()) out += "  // " + c;
}

void print_stmt(const Stmt& s, int indent, std::string& out);

// A statement's body after its header (`if (c)`, `always @(...)`, `label:`): one statement on the
// same line, more as begin ... end. True when it ended with `end`.
bool print_body(const std::vector<Stmt>& body, int indent, std::string& out) {
  if (body.size() == 1) {
    out += ' ';
    print_stmt(body[0], indent, out);
    return body[0].kind == StmtKind::kBlock;
  }
  out += ' ';
  print_stmt(block(body), indent, out);
  return true;
}

void print_stmts(const std::vector<Stmt>& v, int indent, std::string& out) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i == 0 || !v[i].same_line) out += spaces(indent);
    print_stmt(v[i], indent, out);
    out += i + 1 < v.size() && v[i + 1].same_line ? " " : "\n";
  }
}

void print_stmt(const Stmt& s, int indent, std::string& out) {
  switch (s.kind) {
    case StmtKind::kAssign:
      print_expr(s.lhs, out);
      out += " <= ";
      print_expr(s.rhs, out);
      out += ';';
      break;
    case StmtKind::kIf: {
      out += "if (";
      print_expr(s.cond, out);
      out += ')';
      const bool ended_block = print_body(s.body, indent, out);
      if (!s.else_body.empty()) {
        out += ended_block ? " else" : "\n" + spaces(indent) + "else";
        print_body(s.else_body, indent, out);
      }
      break;
    }
    case StmtKind::kCase:
      out += "case (";
      print_expr(s.cond, out);
      out += ")\n";
      for (const CaseItem& c : s.items) {
        out += spaces(indent + 2);
        if (c.labels.empty()) out += "default";
        for (std::size_t i = 0; i < c.labels.size(); ++i) {
          if (i > 0) out += ", ";
          print_expr(c.labels[i], out);
        }
        out += ':';
        print_body(c.body, indent + 2, out);
        out += '\n';
      }
      out += spaces(indent) + "endcase";
      break;
    case StmtKind::kFor:
      out += "for (int " + s.var + " = ";
      print_expr(s.rhs, out);
      out += "; ";
      print_expr(s.cond, out);
      out += "; " + s.var + " = ";
      print_expr(s.lhs, out);
      out += ')';
      print_body(s.body, indent, out);
      break;
    case StmtKind::kBlock:
      out += "begin\n";
      print_stmts(s.body, indent + 2, out);
      out += spaces(indent) + "end";
      break;
    case StmtKind::kAssert:
      out += "assert (";
      print_expr(s.cond, out);
      out += ");";
      break;
  }
  trailing_comment(s.comment, out);
}

void print_item_text(const Item& it, int indent, std::string& out) {
  const std::string pad = spaces(indent);
  switch (it.kind) {
    case ItemKind::kComment: out += pad + (it.text.empty() ? "//" : "// " + it.text) + "\n"; return;
    case ItemKind::kBlank: out += "\n"; return;
    case ItemKind::kDirective: out += it.text + "\n"; return;
    case ItemKind::kPragma:
      out += pad + "/* " + it.text + " */";
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    case ItemKind::kDecl: {
      if (!it.attribute.empty()) out += pad + "(* " + it.attribute + " *)\n";
      out += pad + (it.net == NetKind::kWire ? "wire " : "reg ") + (it.is_signed ? "signed " : "") + range_text(it.range);
      for (std::size_t i = 0; i < it.decls.size(); ++i) {
        const Declarator& d = it.decls[i];
        if (i > 0) out += ", ";
        out += d.name;
        if (!d.dims.empty()) out += ' ';
        for (const int n : d.dims) out += "[0:" + std::to_string(n - 1) + "]";
        if (d.init) out += " = " + expr_text(*d.init);
      }
      out += ';';
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    }
    case ItemKind::kAssign:
      out += pad + "assign " + expr_text(it.lhs) + " = " + expr_text(it.rhs) + ";";
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    case ItemKind::kAlways:
      out += pad + "always @(posedge " + it.text + ")";
      print_body(it.body, indent, out);
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    case ItemKind::kInstance:
      out += pad + it.text + " " + it.name + " (";
      for (std::size_t i = 0; i < it.connections.size(); ++i) {
        const Connection& c = it.connections[i];
        if (i > 0) out += c.break_before ? ",\n" + spaces(indent + 2) : ", ";
        out += "." + c.port + "(" + expr_text(c.expr) + ")";
      }
      out += ");";
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    case ItemKind::kLocalparam: {
      const std::string head = pad + "localparam " + range_text(it.range);
      out += head;
      for (std::size_t i = 0; i < it.params.size(); ++i) {
        const LocalparamEntry& p = it.params[i];
        if (i > 0) out += p.break_before ? ",\n" + spaces(static_cast<int>(head.size())) : ", ";
        out += p.name + " = " + expr_text(p.value);
      }
      out += ';';
      trailing_comment(it.comment, out);
      out += "\n";
      return;
    }
  }
  throw std::logic_error("vast::print: unknown item kind");
}

std::string port_text(const Port& p) {
  return std::string(p.dir == Direction::kInput ? "input " : "output ") + (p.net == NetKind::kWire ? "wire " : "reg ") +
         range_text(p.range) + p.name;
}

}  // namespace

std::string print(const Expr& e) { return expr_text(e); }

std::vector<std::string> print_item(const Item& item, int indent) {
  std::string text;
  print_item_text(item, indent, text);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t p = text.find('\n'); p != std::string::npos; p = text.find('\n', start)) {
    lines.push_back(text.substr(start, p - start));
    start = p + 1;
  }
  return lines;
}

std::string print(const Module& m, std::vector<std::size_t>* item_lines) {
  std::string out;
  for (const Item& i : m.preamble) print_item_text(i, 0, out);
  out += "module " + m.name + " (\n";
  for (std::size_t i = 0; i < m.ports.size(); ++i) out += "  " + port_text(m.ports[i]) + (i + 1 < m.ports.size() ? ",\n" : "\n");
  out += ");\n";
  std::size_t line = 0;
  std::size_t counted = 0;  // characters of `out` whose newlines are in `line`
  if (item_lines) item_lines->clear();
  for (const Item& i : m.items) {
    if (item_lines) {
      for (; counted < out.size(); ++counted) line += out[counted] == '\n';
      item_lines->push_back(line);
    }
    print_item_text(i, 2, out);
  }
  out += "endmodule\n";
  for (const Item& i : m.postamble) print_item_text(i, 0, out);
  return out;
}

// ---- walking ----------------------------------------------------------------------------------

bool RootContext::in_for() const {
  for (const Stmt* s : stmts)
    if (s->kind == StmtKind::kFor) return true;
  return false;
}

namespace {

struct Walker {
  const std::function<void(const Expr&, const RootContext&)>& f;
  RootContext ctx;
  std::vector<int> stages;  // enclosing nonzero stages, innermost last

  void root(const Expr& e, Slot slot) {
    ctx.slot = slot;
    ctx.stage = stages.empty() ? 0 : stages.back();
    f(e, ctx);
    ++ctx.index;
  }
  void push_stage(int s) {
    if (s != 0) stages.push_back(s);
  }
  void pop_stage(int s) {
    if (s != 0) stages.pop_back();
  }
  void stmts(const std::vector<Stmt>& v) {
    for (const Stmt& s : v) stmt(s);
  }
  void stmt(const Stmt& s) {
    push_stage(s.stage);
    ctx.stmts.push_back(&s);
    switch (s.kind) {
      case StmtKind::kAssign:
        root(s.lhs, Slot::kLhs);
        root(s.rhs, Slot::kRhs);
        break;
      case StmtKind::kIf:
        root(s.cond, Slot::kIfCond);
        stmts(s.body);
        stmts(s.else_body);
        break;
      case StmtKind::kCase:
        root(s.cond, Slot::kCaseSubject);
        for (const CaseItem& c : s.items) {
          push_stage(c.stage);
          for (const Expr& l : c.labels) root(l, Slot::kCaseLabel);
          stmts(c.body);
          pop_stage(c.stage);
        }
        break;
      case StmtKind::kFor:
        root(s.rhs, Slot::kForInit);
        root(s.cond, Slot::kForCond);
        root(s.lhs, Slot::kForStep);
        stmts(s.body);
        break;
      case StmtKind::kBlock: stmts(s.body); break;
      case StmtKind::kAssert: root(s.cond, Slot::kAssertCond); break;
    }
    ctx.stmts.pop_back();
    pop_stage(s.stage);
  }
  void item(const Item& it) {
    ctx.item = &it;
    push_stage(it.stage);
    switch (it.kind) {
      case ItemKind::kDecl:
        for (const Declarator& d : it.decls)
          if (d.init) {
            ctx.decl = &d;
            root(*d.init, Slot::kDeclInit);
            ctx.decl = nullptr;
          }
        break;
      case ItemKind::kAssign:
        root(it.lhs, Slot::kAssignLhs);
        root(it.rhs, Slot::kAssignRhs);
        break;
      case ItemKind::kAlways: stmts(it.body); break;
      case ItemKind::kInstance:
        for (const Connection& c : it.connections) {
          ctx.connection = &c;
          root(c.expr, Slot::kConnection);
          ctx.connection = nullptr;
        }
        break;
      case ItemKind::kLocalparam:
        for (const LocalparamEntry& p : it.params) root(p.value, Slot::kParam);
        break;
      default: break;
    }
    pop_stage(it.stage);
  }
};

void nodes(const Expr& e, std::size_t& next, const std::function<void(const Expr&, std::size_t)>& f) {
  f(e, next++);
  for (const Expr& a : e.args) nodes(a, next, f);
}

bool replace_in(Expr& e, std::size_t& next, std::size_t index, Expr& with) {
  if (next++ == index) {
    e = std::move(with);
    return true;
  }
  for (Expr& a : e.args)
    if (replace_in(a, next, index, with)) return true;
  return false;
}

}  // namespace

void for_each_root(const Item& item, const std::function<void(const Expr&, const RootContext&)>& f) {
  Walker w{f, {}, {}};
  w.item(item);
}

void replace_root(Item& item, std::size_t index, Expr with) {
  Expr* target = nullptr;
  for_each_root(item, [&](const Expr& e, const RootContext& c) {
    if (c.index == index) target = const_cast<Expr*>(&e);  // item is not const: neither is e
  });
  if (!target) throw std::out_of_range("vast::replace_root: no root " + std::to_string(index));
  *target = std::move(with);
}

void for_each_node(const Expr& root, const std::function<void(const Expr&, std::size_t)>& f) {
  std::size_t next = 0;
  nodes(root, next, f);
}

Expr replace_node(Expr root, std::size_t index, Expr with) {
  std::size_t next = 0;
  if (!replace_in(root, next, index, with)) throw std::out_of_range("vast::replace_node: no node " + std::to_string(index));
  return root;
}

}  // namespace mppi::rtl::vast
