"""orchestrator: the agent loop, tools, memory, reasoners, traces, HTTP API and web viewer."""
