"""A local stand-in for an OpenAI-compatible chat-completions server (``POST /v1/chat/completions``),
as vLLM, Ollama or llama.cpp serve it, enough for the real ``openai`` SDK.

It records every request and answers with a ``chat.completion`` whose message carries the policy's
text and ``tool_calls`` (arguments as JSON strings; a string given by the policy is sent as is, so a
test can send malformed JSON). Point the SDK at it with base URL ``<url>/v1``.
"""

from __future__ import annotations

import json
import time
from typing import Any

from .fake_chat_server import FakeChatServer, History, Reply


class FakeOpenAI(FakeChatServer):
    path = "/v1/chat/completions"

    def history(self, body: dict[str, Any]) -> History:
        """The tool calls of the assistant messages, in order (unparseable arguments as {})."""
        calls: History = []
        for message in body.get("messages", []):
            if message.get("role") != "assistant":
                continue
            for tc in message.get("tool_calls") or []:
                try:
                    args = json.loads(tc["function"].get("arguments") or "{}")
                except json.JSONDecodeError:
                    args = {}
                calls.append((tc["function"]["name"], args if isinstance(args, dict) else {}))
        return calls

    def response(self, body: dict[str, Any], reply: Reply) -> dict[str, Any]:
        tool_calls = [
            {
                "id": self.next_id("call_"),
                "type": "function",
                "function": {"name": name, "arguments": args if isinstance(args, str) else json.dumps(args)},
            }
            for name, args in reply.calls
        ]
        message: dict[str, Any] = {"role": "assistant", "content": reply.text or None}
        if tool_calls:
            message["tool_calls"] = tool_calls
        return {
            "id": self.next_id("chatcmpl-"),
            "object": "chat.completion",
            "created": int(time.time()),
            "model": body.get("model", "fake-model"),
            "choices": [{"index": 0, "message": message, "finish_reason": "tool_calls" if tool_calls else "stop"}],
            "usage": {"prompt_tokens": 100, "completion_tokens": 20, "total_tokens": 120},
        }

    def error(self, status: int) -> dict[str, Any]:
        return {"error": {"message": f"fake error ({status})", "type": "server_error", "code": status}}
