// The tick's fail-closed contract (tank/tick_status.hpp): a non-finite or wrong-sized input gives +0.0
// torque on every entry from that tick on, books nothing, latches until reset() and is counted — for
// EnergyTank, MultiPortTank (ports and limits) and ConfiguredTank; and the tick is noexcept.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "tank/configured_tank.hpp"
#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#include "tick_checked.hpp"

namespace etank::tank {
namespace {

using In = std::span<const double>;
using Out = std::span<double>;

// The per-tick path cannot throw: every tick call is noexcept and returns a status (a static check, so a
// throwing path added later fails the build, not a test run).
template <class Tank>
constexpr bool tick_is_noexcept() {
  Tank* tank = nullptr;
  In in;
  Out out;
  return noexcept(tank->gate(in, out)) && noexcept(tank->gate_factors(in, in, out)) &&
         noexcept(tank->update_with_displacement(in, in)) && noexcept(tank->gate_factor()) &&
         noexcept(tank->reset()) && noexcept(tank->fault()) && noexcept(tank->fault_count()) &&
         std::is_same_v<decltype(tank->gate(in, out)), TickStatus> &&
         std::is_same_v<decltype(tank->update_with_displacement(in, in)), TankUpdate>;
}
static_assert(tick_is_noexcept<EnergyTank>());
static_assert(tick_is_noexcept<MultiPortTank>());
static_assert(tick_is_noexcept<ConfiguredTank>());
static_assert(noexcept(std::declval<EnergyTank&>().gate(In{}, In{}, Out{})));
static_assert(noexcept(std::declval<EnergyTank&>().update(In{}, In{}, In{})));
static_assert(noexcept(std::declval<MultiPortTank&>().gate(In{}, In{}, Out{})));
static_assert(noexcept(std::declval<MultiPortTank&>().gate_by_level(In{}, Out{})));
static_assert(noexcept(std::declval<MultiPortTank&>().update(In{}, In{}, In{})));
static_assert(std::is_same_v<decltype(std::declval<EnergyTank&>().update(In{}, In{}, In{})), TankUpdate>);
// gate() writes the fault latch: it is not a const member (no mutable state behind const).
static_assert(!std::is_invocable_v<decltype(&EnergyTank::gate_factors), const EnergyTank&, In, In, Out>);
static_assert(!std::is_invocable_v<decltype(&MultiPortTank::gate_factors), const MultiPortTank&, In, In, Out>);

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool all_positive_zero(std::span<const double> values) {
  for (double v : values) {
    if (!(v == 0.0 && !std::signbit(v))) return false;
  }
  return true;
}

// Everything a bad tick must leave alone, compared bit for bit.
struct BookSnapshot {
  EnergyBooks::Quanta spent, refilled, change;
  std::uint64_t level_bits;
  template <class Tank>
  static BookSnapshot of(const Tank& tank) {
    return {tank.books().spent_quanta(), tank.books().refilled_quanta(), tank.books().change_quanta(),
            std::bit_cast<std::uint64_t>(tank.level())};
  }
  bool operator==(const BookSnapshot&) const = default;
};

// The tanks under test: one EnergyTank or MultiPortTank per variant, all open for the whole rollout (a huge
// e0) so that a zero torque can only come from the fault.
enum class Kind { plain, plain_limited, plain_banded_exact, ports, ports_limited };

struct AnyTank {
  std::optional<EnergyTank> plain;
  std::optional<MultiPortTank> multi;
  bool limited = false;

  TickStatus gate(In w, In qdot, Out w_bar) {
    if (plain) return limited ? plain->gate(w, qdot, w_bar) : plain->gate(w, w_bar);
    return limited ? multi->gate(w, qdot, w_bar) : multi->gate(w, w_bar);
  }
  TankUpdate update(In w, In q_before, In q_after) {
    return plain ? plain->update(w, q_before, q_after) : multi->update(w, q_before, q_after);
  }
  TankUpdate update_with_displacement(In w, In dq) {
    return plain ? plain->update_with_displacement(w, dq) : multi->update_with_displacement(w, dq);
  }
  BookSnapshot snapshot() const { return plain ? BookSnapshot::of(*plain) : BookSnapshot::of(*multi); }
  TickStatus fault() const { return plain ? plain->fault() : multi->fault(); }
  std::uint64_t fault_count() const { return plain ? plain->fault_count() : multi->fault_count(); }
  void reset() { plain ? plain->reset() : multi->reset(); }
};

AnyTank make_tank(Kind kind, int dofs) {
  TankConfig config;
  config.initial_energy_j = 1e12;
  AnyTank tank;
  switch (kind) {
    case Kind::plain: tank.plain.emplace(config); break;
    case Kind::plain_limited:
      config.power_limit_w = 0.5;
      tank.plain.emplace(config);
      tank.limited = true;
      break;
    case Kind::plain_banded_exact:
      config.rule = UpdateRule::exact;
      config.smooth_band_j = 1e12;  // the level inside the band: σ < 1 on every tick
      config.threshold_j = 1.0;
      tank.plain.emplace(config);
      break;
    case Kind::ports:
      tank.multi.emplace(config, std::vector<TankPort>{{"arm", static_cast<std::size_t>(dofs), std::nullopt},
                                                       {"gripper", 1, std::nullopt}});
      break;
    case Kind::ports_limited:
      config.power_limit_w = 1.0;
      config.rule = UpdateRule::exact;
      tank.multi.emplace(config, std::vector<TankPort>{{"arm", static_cast<std::size_t>(dofs), 0.5},
                                                       {"gripper", 1, std::nullopt}});
      tank.limited = true;
      break;
  }
  return tank;
}

int torque_size(Kind kind, int dofs) { return kind == Kind::ports || kind == Kind::ports_limited ? dofs + 1 : dofs; }

// Where the fault goes, and what it is.
enum class Input { gate_torque, velocity, update_torque, q_before, q_after, displacement };
enum class Poison { nan, plus_inf, minus_inf, wrong_size };

TickStatus expected_fault(Input input, Poison poison) {
  if (poison == Poison::wrong_size) return TickStatus::fault_size_mismatch;
  switch (input) {
    case Input::gate_torque:
    case Input::update_torque: return TickStatus::fault_nonfinite_torque;
    case Input::velocity: return TickStatus::fault_nonfinite_velocity;
    case Input::q_before:
    case Input::q_after: return TickStatus::fault_nonfinite_position;
    case Input::displacement: return TickStatus::fault_nonfinite_displacement;
  }
  return TickStatus::ok;
}

void poison_vector(std::vector<double>& v, Poison poison, std::size_t entry) {
  switch (poison) {
    case Poison::nan: v[entry % v.size()] = kNaN; break;
    case Poison::plus_inf: v[entry % v.size()] = kInf; break;
    case Poison::minus_inf: v[entry % v.size()] = -kInf; break;
    case Poison::wrong_size: v.push_back(0.25); break;
  }
}

rc::Gen<double> bounded(double scale) {
  return rc::gen::map(rc::gen::inRange(-1000, 1001), [scale](int v) { return scale * v / 1000.0; });
}

// A rollout of random ticks (gate, then the update of what the gate passed); at a random tick one input of
// one call is poisoned. From that tick on every gate writes +0.0 on every entry and says so, and the books
// are bit for bit those before the bad tick; the fault is the one injected, counted once; reset() reopens.
RC_GTEST_PROP(TankFaults, ABadInputAtARandomTickClosesTheTankWithTheBooksUntouched, ()) {
  const Kind kind = *rc::gen::element(Kind::plain, Kind::plain_limited, Kind::plain_banded_exact, Kind::ports,
                                      Kind::ports_limited);
  const int dofs = *rc::gen::inRange(1, 8);
  const int n = torque_size(kind, dofs);
  const int ticks = *rc::gen::inRange(2, 40);
  const int bad_tick = *rc::gen::inRange(0, ticks);
  // A velocity is read only by the limited tanks' gate; a position only by update(q_before, q_after).
  const bool limited = kind == Kind::plain_limited || kind == Kind::ports_limited;
  const Input input = limited ? *rc::gen::element(Input::gate_torque, Input::velocity, Input::update_torque,
                                                  Input::q_before, Input::q_after, Input::displacement)
                              : *rc::gen::element(Input::gate_torque, Input::update_torque, Input::q_before,
                                                  Input::q_after, Input::displacement);
  const Poison poison = *rc::gen::element(Poison::nan, Poison::plus_inf, Poison::minus_inf, Poison::wrong_size);
  const auto entry = static_cast<std::size_t>(*rc::gen::inRange(0, 64));
  const bool use_positions = *rc::gen::arbitrary<bool>();  // update(q_before, q_after) or with the displacement
  // The gate writes over w itself. A plain tank takes a torque of any size, so a longer w gated in place is
  // not a mismatch there: that case is only injected into a separate output.
  const bool plain_any_size = kind == Kind::plain || kind == Kind::plain_banded_exact;
  const bool in_place = *rc::gen::arbitrary<bool>() &&
                        !(plain_any_size && input == Input::gate_torque && poison == Poison::wrong_size);
  const auto torque = *rc::gen::container<std::vector<double>>(static_cast<std::size_t>(n), bounded(50.0));
  const auto velocity = *rc::gen::container<std::vector<double>>(static_cast<std::size_t>(n), bounded(3.0));
  const auto step = *rc::gen::container<std::vector<double>>(static_cast<std::size_t>(n), bounded(0.01));

  AnyTank tank = make_tank(kind, dofs);
  std::vector<double> q(static_cast<std::size_t>(n), 0.1);
  BookSnapshot before_fault{};
  bool closed = false;
  for (int k = 0; k < ticks; ++k) {
    std::vector<double> w = torque, qdot = velocity, w_bar(static_cast<std::size_t>(n), 99.0);
    std::vector<double> q_before = q, q_after = q, dq = step;
    for (std::size_t i = 0; i < q.size(); ++i) q_after[i] = q[i] + step[i];
    for (std::size_t i = 0; i < w.size(); ++i) w[i] *= 1.0 + 0.01 * k;  // a different command every tick
    const bool bad = k == bad_tick;
    if (bad) before_fault = tank.snapshot();
    if (bad && input == Input::gate_torque) poison_vector(w, poison, entry);
    if (bad && input == Input::velocity) poison_vector(qdot, poison, entry);
    if (in_place) w_bar = w;  // same size as w, the poisoned entry included
    const TickStatus gated = in_place ? tank.gate(w, qdot, w) : tank.gate(w, qdot, w_bar);
    const std::vector<double>& applied = in_place ? w : w_bar;
    if (bad && (input == Input::gate_torque || input == Input::velocity)) {
      RC_ASSERT(gated == expected_fault(input, poison));
      closed = true;
    }
    if (closed) {
      RC_ASSERT(is_fault(gated));
      RC_ASSERT(all_positive_zero(applied));  // every entry, the sign bit clear, aliased or not
      RC_ASSERT(tank.snapshot() == before_fault);
    } else {
      RC_ASSERT(!is_fault(gated));
    }

    std::vector<double> w_applied = applied;
    if (bad && input == Input::update_torque) poison_vector(w_applied, poison, entry);
    if (bad && input == Input::q_before) poison_vector(q_before, poison, entry);
    if (bad && input == Input::q_after) poison_vector(q_after, poison, entry);
    if (bad && input == Input::displacement) poison_vector(dq, poison, entry);
    // A position fault needs update(q_before, q_after), a displacement fault the other call.
    const bool positions = input == Input::q_before || input == Input::q_after ||
                           (input != Input::displacement && use_positions);
    const TankUpdate booked =
        positions ? tank.update(w_applied, q_before, q_after) : tank.update_with_displacement(w_applied, dq);
    if (bad && !closed) {
      RC_ASSERT(booked.status == expected_fault(input, poison));
      closed = true;
    }
    if (closed) {
      RC_ASSERT(is_fault(booked.status));
      RC_ASSERT(booked.energy_j == 0.0);
      RC_ASSERT(tank.snapshot() == before_fault);
    } else {
      RC_ASSERT(booked.status == TickStatus::ok);
    }
    q = q_after;
    if (poison == Poison::wrong_size && bad && input == Input::q_after) q.pop_back();
    for (double& v : q) v = std::isfinite(v) ? v : 0.1;
  }
  RC_ASSERT(closed);
  RC_ASSERT(tank.fault() == expected_fault(input, poison));
  RC_ASSERT(tank.fault_count() == 1u);
  tank.reset();
  RC_ASSERT(tank.fault() == TickStatus::ok);
  std::vector<double> w_bar(static_cast<std::size_t>(n));
  const std::vector<double> ones(static_cast<std::size_t>(n), 1.0), zeros(static_cast<std::size_t>(n), 0.0);
  RC_ASSERT(tank.gate(ones, zeros, w_bar) == TickStatus::ok);
  RC_ASSERT(w_bar[0] > 0.0);
  RC_ASSERT(tank.fault_count() == 1u);
}

TEST(TankFaults, ANonFiniteTorqueGatedInPlaceIsZeroedNotApplied) {
  EnergyTank tank(TankConfig{});
  double w[3] = {1.0, kNaN, -2.0};
  EXPECT_EQ(tank.gate(w, w), TickStatus::fault_nonfinite_torque);
  for (double v : w) EXPECT_TRUE(v == 0.0 && !std::signbit(v)) << v;

  MultiPortTank ports(TankConfig{}, {{"arm", 2, 1.0}, {"gripper", 1, std::nullopt}});
  double v[3] = {-1.0, -2.0, kInf};
  const double qdot[3] = {1.0, 1.0, 1.0};
  EXPECT_EQ(ports.gate(v, qdot, v), TickStatus::fault_nonfinite_torque);
  for (double x : v) EXPECT_TRUE(x == 0.0 && !std::signbit(x)) << x;

  ConfiguredTank configured(TankConfig{});
  double c[2] = {-3.0, -kInf};
  EXPECT_EQ(configured.gate(c, c), TickStatus::fault_nonfinite_torque);
  EXPECT_TRUE(all_positive_zero(c));
}

TEST(TankFaults, AWrongSizedOutputIsZeroedOnEveryEntryItHas) {
  EnergyTank tank(TankConfig{});
  const double w[2] = {1.0, 2.0};
  double longer[4] = {5.0, -5.0, 5.0, -5.0}, shorter[1] = {-5.0};
  EXPECT_EQ(tank.gate(w, longer), TickStatus::fault_size_mismatch);
  EXPECT_TRUE(all_positive_zero(longer));
  tank.reset();
  EXPECT_EQ(tank.gate(w, shorter), TickStatus::fault_size_mismatch);
  EXPECT_TRUE(all_positive_zero(shorter));

  MultiPortTank ports(TankConfig{}, {{"arm", 2, std::nullopt}});
  double three[3] = {-1.0, -1.0, -1.0};
  EXPECT_EQ(ports.gate(w, three), TickStatus::fault_size_mismatch);
  EXPECT_TRUE(all_positive_zero(three));
  double factors[3] = {-1.0, -1.0, -1.0};
  ports.reset();
  EXPECT_EQ(ports.gate_factors(w, w, factors), TickStatus::fault_size_mismatch);
  EXPECT_TRUE(all_positive_zero(factors)) << "a simulator scaling its controls by them applies nothing";
}

TEST(TankFaults, TheLatchHoldsUntilResetAndEveryFaultIsCounted) {
  TankConfig config;
  config.initial_energy_j = 10.0;
  EnergyTank tank(config);
  const double w[1] = {1.0}, good_dq[1] = {0.5}, bad_dq[1] = {kNaN};
  double w_bar[1];
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::ok);
  EXPECT_EQ(tank.update_with_displacement(w_bar, good_dq).status, TickStatus::ok);
  EXPECT_EQ(tank.fault(), TickStatus::ok);
  EXPECT_EQ(tank.fault_count(), 0u);

  const TankUpdate refused = tank.update_with_displacement(w_bar, bad_dq);
  EXPECT_EQ(refused.status, TickStatus::fault_nonfinite_displacement);
  EXPECT_EQ(refused.energy_j, 0.0);
  EXPECT_EQ(tank.spent(), 0.5);
  // Closed: valid inputs are refused too, the level's factor reads 0, the first cause is kept.
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::fault_latched);
  EXPECT_EQ(w_bar[0], 0.0);
  EXPECT_EQ(tank.gate_factor(), 0.0);
  EXPECT_EQ(tank.update_with_displacement(w, good_dq).status, TickStatus::fault_latched);
  EXPECT_EQ(tank.spent(), 0.5) << "a closed tank books nothing";
  EXPECT_EQ(tank.fault(), TickStatus::fault_nonfinite_displacement);
  EXPECT_EQ(tank.fault_count(), 1u) << "refusals while closed are not new faults";

  tank.reset();
  EXPECT_EQ(tank.fault(), TickStatus::ok);
  EXPECT_EQ(tank.gate_factor(), 1.0);
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::ok);
  EXPECT_EQ(w_bar[0], 1.0);
  EXPECT_EQ(tank.update_with_displacement(w, bad_dq).status, TickStatus::fault_nonfinite_displacement);
  EXPECT_EQ(tank.fault_count(), 2u);
}

TEST(TankFaults, APowerLimitWithoutTheVelocityFailsClosedForEveryTankKind) {
  TankConfig config;
  config.power_limit_w = 1.0;
  const double w[2] = {1.0, 1.0};
  double w_bar[2] = {7.0, 7.0};
  EnergyTank plain(config);
  EXPECT_EQ(plain.gate(w, w_bar), TickStatus::fault_velocity_required);
  EXPECT_TRUE(all_positive_zero(w_bar));
  EXPECT_EQ(plain.fault(), TickStatus::fault_velocity_required);

  TankConfig shared;
  MultiPortTank port_limited(shared, {{"arm", 1, 1.0}, {"gripper", 1, std::nullopt}});
  EXPECT_TRUE(port_limited.has_power_limit());
  w_bar[0] = w_bar[1] = 7.0;
  EXPECT_EQ(port_limited.gate(w, w_bar), TickStatus::fault_velocity_required);
  EXPECT_TRUE(all_positive_zero(w_bar));

  ConfiguredTank configured(config, {{"arm", 2, std::nullopt}});
  w_bar[0] = w_bar[1] = 7.0;
  EXPECT_EQ(configured.gate(w, w_bar), TickStatus::fault_velocity_required);
  EXPECT_TRUE(all_positive_zero(w_bar));
  EXPECT_EQ(configured.fault(), TickStatus::fault_velocity_required);
}

TEST(TankFaults, DepletionIsAStatusNotAFault) {
  TankConfig config;
  config.initial_energy_j = 1.0;
  EnergyTank tank(config);
  const double w[1] = {-2.0}, dq[1] = {-1.0};
  double w_bar[1];
  EXPECT_EQ(tank.update_with_displacement(w, dq).status, TickStatus::ok);  // 2 J out of 1 J
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::depleted);
  EXPECT_FALSE(is_fault(TickStatus::depleted));
  EXPECT_TRUE(w_bar[0] == 0.0 && !std::signbit(w_bar[0]));
  EXPECT_EQ(tank.fault(), TickStatus::ok);
  EXPECT_EQ(tank.fault_count(), 0u);
}

// Finite inputs whose work cannot be booked (past 2⁶² J), or books past their capacity: fault_overflow, with
// nothing booked — where the books used to throw std::overflow_error out of the tick.
TEST(TankFaults, AnUnbookableWorkOrFullBooksAreAnOverflowFaultThatBooksNothing) {
  TankConfig config;
  config.initial_energy_j = 1e30;
  EnergyTank tank(config);
  const double huge_w[1] = {1e150}, huge_dq[1] = {1e150};
  EXPECT_EQ(tank.update_with_displacement(huge_w, huge_dq).status, TickStatus::fault_overflow);
  EXPECT_EQ(tank.spent(), 0.0);
  tank.reset();
  const double w[1] = {1.0}, dq_cap[1] = {0x1p62}, dq_one[1] = {1.0};
  EXPECT_EQ(tank.update_with_displacement(w, dq_cap).status, TickStatus::ok);  // the books' whole capacity
  const BookSnapshot full = BookSnapshot::of(tank);
  EXPECT_EQ(tank.update_with_displacement(w, dq_one).status, TickStatus::fault_overflow);
  EXPECT_TRUE(BookSnapshot::of(tank) == full);

  MultiPortTank ports(config, {{"arm", 1, std::nullopt}, {"gripper", 1, std::nullopt}});
  const double w2[2] = {1.0, 1.0}, half[2] = {0x1p61, 0x1p61}, more[2] = {0.5, 0.5};
  EXPECT_EQ(ports.update_with_displacement(w2, half).status, TickStatus::ok);
  const BookSnapshot ports_full = BookSnapshot::of(ports);
  const EnergyBooks::Quanta arm_spent = ports.port_books(0).spent_quanta();
  EXPECT_EQ(ports.update_with_displacement(w2, more).status, TickStatus::fault_overflow);
  EXPECT_TRUE(BookSnapshot::of(ports) == ports_full);
  EXPECT_TRUE(ports.port_books(0).spent_quanta() == arm_spent);
}

// A refill that would pass the refilled book's capacity is refused before the same interval's outflows are
// booked: a bad update books nothing, not half of it.
TEST(TankFaults, AMultiPortRefillPastCapacityBooksNeitherItNorTheIntervalsOutflow) {
  TankConfig config;
  config.initial_energy_j = 1.0;
  config.rule = UpdateRule::exact;
  MultiPortTank ports(config, {{"arm", 1, std::nullopt}, {"gripper", 1, std::nullopt}});
  const double w[2] = {1.0, 1.0}, back[2] = {-0x1p62, 0.0}, mixed[2] = {-1.0, 0.5};
  EXPECT_EQ(ports.update_with_displacement(w, back).status, TickStatus::ok);  // 2⁶² J refilled: the capacity
  const BookSnapshot full = BookSnapshot::of(ports);
  const EnergyBooks::Quanta gripper_spent = ports.port_books(1).spent_quanta();
  EXPECT_EQ(ports.update_with_displacement(w, mixed).status, TickStatus::fault_overflow);
  EXPECT_TRUE(BookSnapshot::of(ports) == full);
  EXPECT_TRUE(ports.port_books(1).spent_quanta() == gripper_spent) << "the gripper's 0.5 J outflow not booked";
}

TEST(TickStatus, NamesAndFaultsAreStated) {
  EXPECT_FALSE(is_fault(TickStatus::ok));
  EXPECT_FALSE(is_fault(TickStatus::depleted));
  for (TickStatus s : {TickStatus::fault_size_mismatch, TickStatus::fault_nonfinite_torque,
                       TickStatus::fault_nonfinite_velocity, TickStatus::fault_nonfinite_position,
                       TickStatus::fault_nonfinite_displacement, TickStatus::fault_overflow,
                       TickStatus::fault_velocity_required, TickStatus::fault_latched}) {
    EXPECT_TRUE(is_fault(s)) << to_string(s);
    EXPECT_EQ(to_string(s).substr(0, 6), "fault_");
    EXPECT_FALSE(describe(s).empty());
  }
  static_assert(to_string(TickStatus::fault_nonfinite_torque) == "fault_nonfinite_torque");
}

}  // namespace
}  // namespace etank::tank
