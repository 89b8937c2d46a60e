#include "fuzzy/dsl/parameters.hpp"

#include <fmt/format.h>

#include <fnmatch.h>

#include <cmath>
#include <cstdlib>
#include <variant>

#include "fuzzy/engine/shortest.hpp"

namespace fuzzy::dsl {

std::vector<NumberSite> number_sites(const ast::File& file) {
  std::vector<NumberSite> sites;
  for (const auto& declaration : file.declarations) {
    if (const auto* input = std::get_if<ast::InputDecl>(&declaration)) {
      for (const auto& end : {input->range_low, input->range_high})
        if (end) sites.push_back({NumberSite::Kind::range_end, input->name.text, "", *end});
      for (const auto& term : input->terms)
        for (const auto& b : term.breakpoints) sites.push_back({NumberSite::Kind::breakpoint, input->name.text, term.name.text, b});
    } else if (const auto* output = std::get_if<ast::OutputDecl>(&declaration)) {
      for (const auto& term : output->terms) sites.push_back({NumberSite::Kind::singleton, output->name.text, term.name.text, term.value});
    }
  }
  return sites;
}

std::vector<std::size_t> sites_named(const std::vector<NumberSite>& sites, std::string_view target) {
  const auto dot = target.find('.');
  const std::string variable(target.substr(0, dot));
  const std::string term = dot == std::string_view::npos ? std::string() : std::string(target.substr(dot + 1));
  const auto matches = [](const std::string& pattern, const std::string& name) { return fnmatch(pattern.c_str(), name.c_str(), 0) == 0; };
  std::vector<std::size_t> named;
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (matches(variable, sites[i].variable) && (dot == std::string_view::npos || (!sites[i].term.empty() && matches(term, sites[i].term))))
      named.push_back(i);
  return named;
}

std::string rounded_text(double value, int digits) {
  const std::string text = fmt::format("{:.{}g}", value, digits);
  return shortest(std::strtod(text.c_str(), nullptr));
}

std::string with_numbers(const Source& source, const std::vector<NumberSite>& sites, std::span<const std::string> texts) {
  std::string out;
  std::size_t copied = 0;
  for (std::size_t i = 0; i < sites.size(); ++i) {  // sites are in source order
    const auto& n = sites[i].number;
    out.append(source.text, copied, n.position.byte - copied);
    out += texts[i];
    copied = n.position.byte + n.text.size();
  }
  out.append(source.text, copied);
  return out;
}

}  // namespace fuzzy::dsl
