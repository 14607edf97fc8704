"""vla_server: a language-conditioned visuomotor policy: openpi-compatible infer and server-side rollouts."""
