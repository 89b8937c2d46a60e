#include <tao/pegtl.hpp>

#include "actions.hpp"
#include "errors.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "grammar.hpp"

namespace fuzzy::dsl {

std::optional<ast::File> parse(const Source& source, Diagnostics& diagnostics) {
  tao::pegtl::memory_input in(source.text, source.name);
  Builder builder;
  try {
    tao::pegtl::parse<grammar::file, action, control>(in, builder);
  } catch (const tao::pegtl::parse_error& e) {
    const auto& p = e.positions().front();
    diagnostics.error({p.line, p.column, p.byte}, std::string(e.message()));
    return std::nullopt;
  }
  return std::move(builder.file);
}

std::optional<Model> load(const Source& source, Diagnostics& diagnostics) {
  auto file = parse(source, diagnostics);
  if (!file) return std::nullopt;
  return lower(*file, source, diagnostics);
}

}  // namespace fuzzy::dsl
