"""A local stand-in for the Anthropic Messages API (``POST /v1/messages``), enough for the real SDK.

It records every request and answers with a ``message`` whose content is the policy's text and
``tool_use`` blocks (see :mod:`.fake_chat_server`). Point the SDK at it with
``ANTHROPIC_BASE_URL=<url>`` (the SDK appends ``/v1/messages``).
"""

from __future__ import annotations

import json
from typing import Any

from .fake_chat_server import FakeChatServer, History, Reply

ERROR_TYPES = {
    400: "invalid_request_error",
    401: "authentication_error",
    403: "permission_error",
    404: "not_found_error",
    429: "rate_limit_error",
    500: "api_error",
    529: "overloaded_error",
}


class FakeAnthropic(FakeChatServer):
    path = "/v1/messages"

    def history(self, body: dict[str, Any]) -> History:
        """The tool_use blocks of the assistant turns, in order."""
        calls: History = []
        for message in body.get("messages", []):
            if message.get("role") != "assistant" or isinstance(message.get("content"), str):
                continue
            for block in message["content"]:
                if block.get("type") == "tool_use":
                    calls.append((block["name"], block.get("input") or {}))
        return calls

    def response(self, body: dict[str, Any], reply: Reply) -> dict[str, Any]:
        content: list[dict[str, Any]] = [{"type": "text", "text": reply.text}] if reply.text else []
        for name, args in reply.calls:
            value = json.loads(args) if isinstance(args, str) else args
            content.append({"type": "tool_use", "id": self.next_id("toolu_"), "name": name, "input": value})
        return {
            "id": self.next_id("msg_"),
            "type": "message",
            "role": "assistant",
            "model": body.get("model", "claude-fake"),
            "content": content,
            "stop_reason": "tool_use" if reply.calls else "end_turn",
            "stop_sequence": None,
            "usage": {"input_tokens": 100, "output_tokens": 20},
        }

    def error(self, status: int) -> dict[str, Any]:
        kind = ERROR_TYPES.get(status, "api_error")
        return {"type": "error", "error": {"type": kind, "message": f"fake {kind} ({status})"}}
