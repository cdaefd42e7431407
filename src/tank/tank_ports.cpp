#include "tank/tank_ports.hpp"

#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace etank::tank {
namespace {

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

// The shortest text that reads back to the same double.
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

bool is_port_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// Whole text as an integer >= 0, or nullopt (no sign, no spaces inside, no trailing characters).
std::optional<std::size_t> whole_number(std::string_view text) {
  if (text.empty() || text.size() > 9) return std::nullopt;  // 9 digits: far beyond any robot, no overflow
  std::size_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  return value;
}

std::optional<double> finite_number(std::string_view text) {
  const std::string copy(text);
  if (copy.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  return value;
}

TankPort parse_port(std::string_view part) {
  const std::string quoted = "'" + std::string(part) + "'";
  const auto colon = part.find(':');
  if (colon == std::string_view::npos) fail("tank port " + quoted + " must look like NAME:DOFS[@WATTS]");
  TankPort port;
  port.name = std::string(trimmed(part.substr(0, colon)));
  std::string_view rest = part.substr(colon + 1);
  const auto at = rest.find('@');
  const std::string_view dofs_text = trimmed(rest.substr(0, at));
  const std::optional<std::size_t> dofs = whole_number(dofs_text);
  if (!dofs) {
    fail("tank port " + quoted + ": '" + std::string(dofs_text) + "' is not a number of dofs (NAME:DOFS[@WATTS])");
  }
  port.dofs = *dofs;
  if (at != std::string_view::npos) {
    const std::string_view limit_text = trimmed(rest.substr(at + 1));
    const std::optional<double> limit = finite_number(limit_text);
    if (!limit) {
      fail("tank port " + quoted + ": '" + std::string(limit_text) + "' is not a finite power in W (NAME:DOFS@WATTS)");
    }
    port.power_limit_w = *limit;
  }
  return port;
}

}  // namespace

void validate_ports(std::span<const TankPort> ports) {
  if (ports.empty()) fail("tank ports: needs at least one port");
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const TankPort& port = ports[i];
    if (port.name.empty()) fail("tank port " + std::to_string(i + 1) + " has an empty name");
    if (!is_port_name(port.name)) {
      fail("tank port '" + port.name + "': a name may hold only letters, digits and '_' (it names log columns)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (ports[j].name == port.name) fail("tank port '" + port.name + "' is named twice");
    }
    if (port.dofs == 0) fail("tank port '" + port.name + "' has 0 dofs (a port needs at least one joint)");
    if (port.power_limit_w && !(std::isfinite(*port.power_limit_w) && *port.power_limit_w > 0.0)) {
      fail("tank port '" + port.name + "' power_limit_w = " + number(*port.power_limit_w) +
           ": must be a finite power > 0 W");
    }
  }
}

std::vector<TankPort> parse_tank_ports(std::string_view text) {
  std::vector<TankPort> ports;
  if (trimmed(text).empty()) fail("tank ports: '' names no port (expected NAME:DOFS[@WATTS],...)");
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string_view part = trimmed(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (part.empty()) fail("tank ports '" + std::string(text) + "': an empty port between commas");
    ports.push_back(parse_port(part));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  validate_ports(ports);
  return ports;
}

std::string to_string(std::span<const TankPort> ports) {
  std::string text;
  for (const TankPort& port : ports) {
    if (!text.empty()) text += ',';
    text += port.name + ':' + std::to_string(port.dofs);
    if (port.power_limit_w) text += '@' + number(*port.power_limit_w);
  }
  return text;
}

}  // namespace etank::tank
