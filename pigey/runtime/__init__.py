"""The runtime every Pigey service shares: configuration, logging, serving, bring-up."""
