// FusedSacLearner's checkpoint entries: SacLearner's names and shapes (rl/sac.cpp), so that either learner
// reads what the other wrote. Parameters are the modules' (aliasing the flat buffers); each Adam moment is
// the parameter's view of the flat moment buffer, under torch::optim::Adam's per-parameter index.
#include <fmt/format.h>

#include "io/error.hpp"
#include "rl/fused_sac.hpp"
#include "rl/learner_state.hpp"

namespace etank::rl {
namespace {

struct AdamEntry {
  const char* name;
  const FlatParameters* layout;  // nullptr: log α alone
  FlatAdam* adam;
};

std::string adam_prefix(const char* name, std::size_t index) { return fmt::format("{}.{}.", name, index); }

torch::Tensor moment_view(const AdamEntry& entry, const torch::Tensor& moment, std::size_t index) {
  return entry.layout ? entry.layout->view_of(moment, index) : moment;
}

// The step count of one network's Adam as a checkpoint gives it: one count, or none before the first step.
// torch::optim::Adam counts per parameter; SacLearner's parameters all step together, so they agree.
std::int64_t adam_steps(const std::map<std::string, torch::Tensor>& state, const char* name, std::size_t count) {
  std::int64_t steps = -1;
  std::size_t present = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string key = adam_prefix(name, i) + "step";
    if (!state.count(key)) continue;
    ++present;
    const std::int64_t these = checked_entry(state, key, torch::zeros({1}, torch::kInt64)).item<std::int64_t>();
    if (steps >= 0 && these != steps)
      throw UserError(fmt::format("checkpoint: the Adam step counts of '{}' differ between parameters ({} and {}); "
                                  "this learner keeps one per network", name, steps, these));
    steps = these;
  }
  if (present != 0 && present != count)
    throw UserError(fmt::format("checkpoint: Adam state of '{}' covers {} of {} parameters", name, present, count));
  return std::max<std::int64_t>(steps, 0);
}

}  // namespace

std::map<std::string, torch::Tensor> FusedSacLearner::state() const {
  std::map<std::string, torch::Tensor> state;
  for (const auto& [module_name, module] :
       {std::pair<std::string, const torch::nn::Module*>{"actor", actor_.get()}, {"critic", critic_.get()},
        {"critic_target", critic_target_.get()}})
    for (const auto& item : module->named_parameters())
      state[module_name + "." + item.key()] = item.value().detach().contiguous();  // w0 is a strided view
  state["log_alpha"] = log_alpha_;
  state["generator"] = generator_.get_state();
  state["updates"] = torch::tensor({updates_}, torch::kInt64);
  auto& self = const_cast<FusedSacLearner&>(*this);  // the entries are copies or views read by the caller
  for (const AdamEntry& entry : {AdamEntry{"actor_adam", &actor_flat_, &self.actor_adam_},
                                 AdamEntry{"critic_adam", &critic_flat_, &self.critic_adam_},
                                 AdamEntry{"alpha_adam", nullptr, &self.alpha_adam_}}) {
    if (entry.adam->steps() == 0) continue;  // no step taken yet: SacLearner writes no Adam entries either
    const std::size_t count = entry.layout ? entry.layout->count() : 1;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string prefix = adam_prefix(entry.name, i);
      state[prefix + "m"] = moment_view(entry, entry.adam->first_moment(), i).contiguous();
      state[prefix + "v"] = moment_view(entry, entry.adam->second_moment(), i).contiguous();
      state[prefix + "step"] = torch::tensor({entry.adam->steps()}, torch::kInt64);
    }
  }
  return state;
}

void FusedSacLearner::load_state(const std::map<std::string, torch::Tensor>& state) {
  torch::NoGradGuard no_grad;
  for (const auto& [module_name, module] :
       {std::pair<std::string, torch::nn::Module*>{"actor", actor_.get()}, {"critic", critic_.get()},
        {"critic_target", critic_target_.get()}})
    for (auto& item : module->named_parameters())
      item.value().copy_(checked_entry(state, module_name + "." + item.key(), item.value()));
  log_alpha_.copy_(checked_entry(state, "log_alpha", log_alpha_));
  updates_ = checked_entry(state, "updates", torch::zeros({1}, torch::kInt64)).item<std::int64_t>();
  const auto generator = state.find("generator");
  if (generator == state.end()) throw UserError("checkpoint: missing entry 'generator'");
  generator_.set_state(generator->second);
  for (const AdamEntry& entry : {AdamEntry{"actor_adam", &actor_flat_, &actor_adam_},
                                 AdamEntry{"critic_adam", &critic_flat_, &critic_adam_},
                                 AdamEntry{"alpha_adam", nullptr, &alpha_adam_}}) {
    const std::size_t count = entry.layout ? entry.layout->count() : 1;
    const std::int64_t steps = adam_steps(state, entry.name, count);
    entry.adam->set_steps(steps);
    entry.adam->first_moment().zero_();
    entry.adam->second_moment().zero_();
    if (steps == 0) continue;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string prefix = adam_prefix(entry.name, i);
      torch::Tensor m = moment_view(entry, entry.adam->first_moment(), i);
      torch::Tensor v = moment_view(entry, entry.adam->second_moment(), i);
      m.copy_(checked_entry(state, prefix + "m", m));
      v.copy_(checked_entry(state, prefix + "v", v));
    }
  }
}

}  // namespace etank::rl
