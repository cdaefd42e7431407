#include "rl/torchscript.hpp"

#include <torch/script.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/distributions.hpp"

namespace etank::rl {
namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// TorchScript's interpreter reports "The following operation failed..." first and the cause (e.g.
// "RuntimeError: mat1 and mat2 shapes cannot be multiplied (1x44 and 3x256)") last: take the cause.
std::string cause_of(const std::string& text) {
  const std::size_t runtime = text.rfind("RuntimeError: ");
  if (runtime != std::string::npos) return first_line(text.substr(runtime + 14));
  std::string last;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
    start = end + 1;
  }
  return last.empty() ? first_line(text) : last;
}

// How many observation values the module takes, when it says: etank's own exports carry the normaliser's mean
// [1, O]; otherwise the first weight matrix [out, in] of the first layer.
std::optional<std::int64_t> expected_observation_size(const torch::jit::Module& module) {
  if (module.hasattr("obs_mean")) {
    const c10::IValue mean = module.attr("obs_mean");
    if (mean.isTensor() && mean.toTensor().dim() == 2) return mean.toTensor().size(1);
  }
  for (const auto& parameter : module.named_parameters(/*recurse=*/true))
    if (parameter.value.dim() == 2) return parameter.value.size(1);
  return std::nullopt;
}


class TorchScriptPolicy final : public core::Policy {
 public:
  TorchScriptPolicy(torch::jit::Module module, std::string name, std::size_t observation_size, std::size_t action_size)
      : module_(std::move(module)),
        name_(std::move(name)),
        input_(torch::zeros({1, static_cast<std::int64_t>(observation_size)}, torch::kFloat32)),
        action_size_(action_size) {}

  std::size_t action_size() const override { return action_size_; }

  void act(std::span<const double> observation, std::span<double> action) override {
    float* input = input_.data_ptr<float>();
    for (std::size_t i = 0; i < observation.size(); ++i) input[i] = static_cast<float>(observation[i]);
    torch::NoGradGuard no_grad;
    torch::Tensor output;
    try {
      output = module_.forward({input_}).toTensor().to(torch::kFloat64).contiguous();
    } catch (const std::exception& error) {  // torch::jit::JITException is not a c10::Error
      throw UserError(fmt::format("policy torchscript:{}: forward failed ({})", name_, first_line(error.what())));
    }
    const double* values = output.data_ptr<double>();
    for (std::size_t j = 0; j < action_size_; ++j) {
      if (!std::isfinite(values[j]))
        throw UserError(fmt::format("policy torchscript:{}: action component {} is {}", name_, j, values[j]));
      action[j] = std::clamp(values[j], -1.0, 1.0);  // the action space is [-1, 1]^A
    }
  }

 private:
  torch::jit::Module module_;
  std::string name_;
  torch::Tensor input_;
  std::size_t action_size_;
};


}  // namespace

void export_deterministic_actor(SacAgent& agent, const std::filesystem::path& path) {
  const ActorImpl& actor = agent.learner().actor_module();
  torch::jit::Module module("EtankDeterministicActor");
  const ObservationNormalizer& norm = agent.observations();
  const auto stats_tensor = [](const std::vector<double>& values) {
    return torch::tensor(values, torch::kFloat64).to(torch::kFloat32).view({1, -1});
  };
  module.register_buffer("obs_mean", stats_tensor(norm.stats().mean));
  module.register_buffer("obs_std", torch::sqrt(stats_tensor(norm.stats().var) + kNormalizationEpsilon));
  std::string body = "        x = observation.float()\n"
                     "        single = x.dim() == 1\n"
                     "        if single:\n"
                     "            x = x.unsqueeze(0)\n";
  if (norm.enabled())
    body += fmt::format("        x = torch.clamp((x - self.obs_mean) / self.obs_std, -{0}, {0})\n", norm.clip());
  // Weights stored as [in, out] so each layer is one addmm.
  for (std::size_t l = 0; l < actor.trunk().size(); ++l) {
    module.register_buffer(fmt::format("w{}", l), actor.trunk()[l]->weight.detach().t().contiguous());
    module.register_buffer(fmt::format("b{}", l), actor.trunk()[l]->bias.detach().clone());
    body += fmt::format("        x = torch.relu(torch.addmm(self.b{0}, x, self.w{0}))\n", l);
  }
  module.register_buffer("w_mean", actor.mean_head()->weight.detach().t().contiguous());
  module.register_buffer("b_mean", actor.mean_head()->bias.detach().clone());
  body += "        mean = torch.addmm(self.b_mean, x, self.w_mean)\n";
  if (actor.shape().gsde) body += fmt::format("        mean = torch.clamp(mean, -{0}, {0})\n", kGsdeMeanClip);
  body += "        action = torch.tanh(mean)\n"
          "        if single:\n"
          "            action = action.squeeze(0)\n"
          "        return action\n";
  module.define("def forward(self, observation: Tensor) -> Tensor:\n" + body);
  std::ostringstream bytes;
  module.save(bytes);
  io::write_file_atomic(path, bytes.str());
}

std::unique_ptr<core::Policy> load_torchscript_policy(const std::filesystem::path& path, const core::EnvSpec& env) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) throw UserError(fmt::format("policy torchscript:{}: no such file", name));
  torch::jit::Module module;
  try {
    module = torch::jit::load(name);
  } catch (const c10::Error& error) {
    throw UserError(fmt::format("policy torchscript:{}: not a TorchScript module ({})", name,
                                first_line(error.what_without_backtrace())));
  }
  module.eval();
  torch::Tensor output;
  try {
    torch::NoGradGuard no_grad;
    const auto probe = torch::zeros({1, static_cast<std::int64_t>(env.observation_size)}, torch::kFloat32);
    const c10::IValue value = module.forward({probe});
    if (!value.isTensor()) throw UserError(fmt::format("policy torchscript:{}: forward does not return a tensor", name));
    output = value.toTensor();
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& error) {  // c10::Error, or torch::jit::JITException from the interpreter
    const std::optional<std::int64_t> expected = expected_observation_size(module);
    const std::string sizes =
        expected && *expected != static_cast<std::int64_t>(env.observation_size)
            ? fmt::format(": the module takes {} observation values, environment '{}' gives {}", *expected, env.name,
                          env.observation_size)
            : "";
    throw UserError(fmt::format("policy torchscript:{}: forward fails on a [1, {}] float observation{} ({})", name,
                                env.observation_size, sizes, cause_of(error.what())));
  }
  if (output.numel() != static_cast<std::int64_t>(env.action_size))
    throw UserError(fmt::format("policy torchscript:{}: the module outputs {} values per observation, but environment "
                                "'{}' has {} action dimensions",
                                name, output.numel(), env.name, env.action_size));
  return std::make_unique<TorchScriptPolicy>(std::move(module), name, env.observation_size, env.action_size);
}

}  // namespace etank::rl
