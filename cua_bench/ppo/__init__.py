"""PPO over environment steps: returns and advantages (GAE with a terminal reward),
normalization, and the minibatch loss. The training loop that uses them is
``cua-bench finetune``."""

from cua_bench.ppo.advantages import episode_bounds, gae, terminal_rewards
from cua_bench.ppo.loss import LossTerms, explained_variance, ppo_loss
from cua_bench.ppo.normalize import NORMS, normalize

__all__ = [
    "NORMS",
    "LossTerms",
    "episode_bounds",
    "explained_variance",
    "gae",
    "normalize",
    "ppo_loss",
    "terminal_rewards",
]
