#pragma once
// The expression reader of model fields: numbers, names, + - * / ^, parentheses and the
// functions sin cos tan asin acos atan atan2 sqrt exp log abs, with the resource limits of
// symdyn/limits.hpp checked while it reads (before anything large is built). Internal to the
// generator library; symbols.cpp turns its failures into located InputErrors.
//
// Semantics as GiNaC's reader: - and / associate left, ^ right and binds tighter than a unary
// sign (-x^2 = -(x^2), 2^-3 = 1/8); decimal literals are exact rationals (0.4318 = 2159/5000).

#include <ginac/ginac.h>

#include <stdexcept>
#include <string>

namespace symdyn::parse {

// Why an expression was refused. `message` says what is wrong and what to write instead.
struct ReadError : std::runtime_error {
  enum class Kind { Syntax, UnknownName, DivisionByZero, Limit, Undefined };
  Kind kind;
  std::string name;  // the unknown name (UnknownName)
  ReadError(Kind k, const std::string& message, std::string n = {})
      : std::runtime_error(message), kind(k), name(std::move(n)) {}
};

// Reads `text` over the names in `table` (plus pi). Throws ReadError.
GiNaC::ex read_expression(const std::string& text, const GiNaC::symtab& table);

// An upper bound on the number of terms of e.expand() (the multinomial count for powers of sums),
// computed without expanding; the largest over e and all its subexpressions.
double expanded_terms_bound(const GiNaC::ex& e);

}  // namespace symdyn::parse
