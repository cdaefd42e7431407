"""gymnasium.register / registry / make and EnvSpec as etank uses them: an id's entry point ("module:name") is
called with the registered keywords updated by make's; make's max_episode_steps (or the registered one, -1: none)
becomes a TimeLimit around the environment, whose spec is the id's with the keywords it was made with."""
import dataclasses
import importlib
import warnings


@dataclasses.dataclass
class EnvSpec:
    id: str
    entry_point: object = None
    reward_threshold: float = None
    nondeterministic: bool = False
    max_episode_steps: int = None
    order_enforce: bool = True
    disable_env_checker: bool = False
    kwargs: dict = dataclasses.field(default_factory=dict)

    def make(self, **kwargs):
        return make(self, **kwargs)


registry = {}


def register(id, **fields):
    if id in registry:
        warnings.warn(f"Overriding environment {id} already in registry.")  # as Gymnasium's logger warns
    registry[id] = EnvSpec(id=id, **fields)


def make(id, max_episode_steps=None, **kwargs):
    from .. import Env, wrappers

    spec = id if isinstance(id, EnvSpec) else registry[id]
    arguments = {**spec.kwargs, **kwargs}
    module, name = spec.entry_point.split(":")
    env = getattr(importlib.import_module(module), name)(**arguments)
    if not isinstance(env, Env):
        raise TypeError(f"{spec.id}: the entry point made a {type(env)}, not a gymnasium.Env")
    env.unwrapped.spec = dataclasses.replace(spec, kwargs=arguments, max_episode_steps=None)
    limit = max_episode_steps if max_episode_steps is not None else spec.max_episode_steps
    return env if limit is None or limit == -1 else wrappers.TimeLimit(env, limit)
