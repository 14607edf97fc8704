// Pigey viewer: the episode list, a submit form, and the live episode over server-sent events.
// No build step and no dependencies. Data is written with textContent only (never as HTML).
"use strict";

const FINAL = ["done", "max_steps", "aborted_consecutive_fails", "reasoner_error", "cancelled", "error"];
const KINDS = ["episode_start", "reasoner_turn", "tool_result", "open_loop_plan", "episode_end"];
const state = { token: sessionStorage.getItem("pigey_token") || "", selected: null, source: null, calls: {} };

const $ = (id) => document.getElementById(id);

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs || {})) {
    if (key === "class") node.className = value;
    else if (key.startsWith("data-")) node.setAttribute(key, value);
    else node[key] = value;
  }
  for (const child of children) {
    if (child === null || child === undefined) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

// EventSource, <img> and <a> cannot send the bearer header: POST /v1/session sets an HttpOnly
// cookie the server accepts on GET routes (the token never goes into a URL).
async function openSession() {
  if (state.token) await api("/v1/session", { method: "POST" });
}

async function api(path, options = {}) {
  const headers = { ...(options.headers || {}) };
  if (state.token) headers["Authorization"] = "Bearer " + state.token;
  const response = await fetch(path, { ...options, headers });
  if (response.status === 401 || response.status === 403) $("token-form").hidden = false;
  return response;
}

function formatCall(call) {
  if (!call) return "(no call)";
  const args = Object.entries(call.args || {}).map(([k, v]) => `${k}=${JSON.stringify(v)}`);
  return `${call.name}(${args.join(", ")})`;
}

function statusBadge(status) {
  return el("span", { class: "status " + status, "data-status": status }, status);
}

// -- episode list -----------------------------------------------------------------------------------

async function refreshList() {
  let body;
  try {
    const response = await api("/v1/episodes?limit=50");
    if (!response.ok) return;
    body = await response.json();
  } catch (err) {
    return;
  }
  const list = $("episodes");
  list.replaceChildren(
    ...body.data.map((ep) => {
      const item = el(
        "li",
        { class: ep.id === state.selected ? "selected" : "", "data-id": ep.id, title: ep.id },
        statusBadge(ep.status),
        " ",
        el("code", {}, ep.id),
        el("span", { class: "instr" }, ep.instruction),
      );
      item.addEventListener("click", () => select(ep.id));
      return item;
    }),
  );
  if (state.selected === null && body.data.length) {
    const live = body.data.find((ep) => ep.status === "running") || body.data[0];
    select(live.id);
  }
}

// -- one episode -------------------------------------------------------------------------------------

async function select(id) {
  if (state.source) state.source.close();
  state.source = null;
  state.selected = id;
  state.calls = {};
  const url = new URL(location.href);
  url.searchParams.set("episode", id);
  history.replaceState(null, "", url);
  for (const item of $("episodes").children) item.classList.toggle("selected", item.dataset.id === id);

  const section = $("episode");
  section.replaceChildren(el("p", { class: "meta" }, "loading ", id, "…"));
  const response = await api(`/v1/episodes/${encodeURIComponent(id)}`);
  if (!response.ok) {
    const detail = (await response.json().catch(() => ({}))).detail || response.statusText;
    section.replaceChildren(el("p", { class: "error" }, `episode ${id}: ${detail}`));
    return;
  }
  const ep = await response.json();
  const cancel = el("button", { id: "cancel", type: "button" }, "Cancel");
  cancel.hidden = FINAL.includes(ep.status);
  cancel.addEventListener("click", async () => {
    cancel.disabled = true;
    await api(`/v1/episodes/${encodeURIComponent(id)}/cancel`, { method: "POST" });
  });
  section.replaceChildren(
    el("h2", { id: "episode-instruction" }, ep.instruction),
    el(
      "p",
      { class: "meta" },
      el("span", { id: "episode-status" }, statusBadge(ep.status)),
      ` ${ep.condition} · reasoner ${ep.reasoner} · max ${ep.max_steps} steps · `,
      el("code", {}, ep.id),
      " ",
      cancel,
    ),
    el("div", { id: "plan" }),
    el("div", { id: "steps" }),
    el("div", { id: "final" }),
  );
  follow(id);
}

function follow(id) {
  const source = new EventSource(`/v1/episodes/${encodeURIComponent(id)}/events`);
  state.source = source;
  for (const kind of KINDS) {
    source.addEventListener(kind, (message) => {
      if (state.selected !== id) return;
      const event = JSON.parse(message.data);
      handlers[kind](event, id);
      if (kind === "episode_end") {
        source.close();
        refreshList();
      }
    });
  }
}

function setStatus(status) {
  const holder = $("episode-status");
  if (holder) holder.replaceChildren(statusBadge(status));
  const cancel = $("cancel");
  if (cancel) cancel.hidden = FINAL.includes(status);
}

function stepCard(callId) {
  let card = state.calls[callId];
  if (!card) {
    card = el(
      "div",
      { class: "step pending" },
      el("div", { class: "head" }),
      el("div", { class: "thought" }),
      el("div", { class: "outcome" }, "running…"),
      el("div", { class: "images" }),
    );
    if (callId) state.calls[callId] = card;
    $("steps").append(card);
  }
  return card;
}

// The episode's H.264 MP4, inline. Its state is mirrored in data-* attributes (ready-state, duration, error)
// and a caption, so a reader and a headless test see whether it plays.
function episodeVideo(src) {
  const caption = el("figcaption", { class: "meta" }, "loading video…");
  const video = el("video", { id: "episode-video", controls: true, muted: true, playsInline: true, preload: "auto" });
  const update = () => {
    video.setAttribute("data-ready-state", String(video.readyState));
    if (Number.isFinite(video.duration)) {
      video.setAttribute("data-duration", video.duration.toFixed(3));
      caption.textContent = `video: ${video.duration.toFixed(1)} s (${video.videoWidth}×${video.videoHeight})`;
    }
  };
  for (const name of ["loadedmetadata", "loadeddata", "canplay", "canplaythrough", "durationchange"]) {
    video.addEventListener(name, update);
  }
  video.addEventListener("error", () => {
    const code = video.error ? video.error.code : 0;
    video.setAttribute("data-error", String(code));
    caption.textContent = code === 4 ? "no video for this episode (or the browser cannot play it)" : "the video did not load";
  });
  video.src = src;
  return el("figure", { class: "episode-video" }, video, caption);
}

const handlers = {
  episode_start(event) {
    setStatus("running");
  },
  reasoner_turn(event) {
    const card = stepCard(event.call && event.call.id);
    card.querySelector(".thought").textContent = event.thought || "";
    card.querySelector(".head").textContent = `Step ${event.step + 1}: ${formatCall(event.call)}`;
    if (event.call) card.dataset.tool = event.call.name;
  },
  tool_result(event, id) {
    const result = event.result || {};
    const card = stepCard(event.call && event.call.id);
    card.classList.remove("pending");
    card.classList.add(result.ok ? "ok" : "failed");
    card.dataset.step = event.step;
    card.dataset.tool = event.call.name;
    card.querySelector(".head").textContent = `Step ${event.step}: ${formatCall(event.call)}`;
    const outcome = card.querySelector(".outcome");
    const code = result.failure || result.rule_violated;
    outcome.className = "outcome " + (result.ok ? "ok" : "failed");
    outcome.textContent =
      (result.ok ? "ok" : `failed: ${code || "?"}`) +
      (result.message ? ` — ${result.message}` : "") +
      ` (${(event.elapsed_s || 0).toFixed(2)} s)`;
    const images = card.querySelector(".images");
    images.replaceChildren(
      ...(event.image_urls || []).map((url) =>
        el("img", { src: url, alt: url.split("/").pop(), loading: "lazy" }),
      ),
    );
  },
  open_loop_plan(event) {
    $("plan").replaceChildren(
      el("p", { class: "meta" }, "open-loop plan: ", (event.plan || []).map(formatCall).join(" → ") || "(empty)"),
    );
  },
  episode_end(event, id) {
    setStatus(event.final_status);
    const src = `/v1/episodes/${encodeURIComponent(id)}/video`; // the session cookie authorises it
    $("final").replaceChildren(
      el(
        "div",
        { class: "final", "data-final-status": event.final_status },
        `Final status: ${event.final_status}`,
        event.message ? ` — ${event.message}` : "",
        ` · ${event.steps} steps in ${event.wall_s} s · `,
        el("a", { href: src, download: `${id}.mp4` }, "download video"),
      ),
      episodeVideo(src),
    );
  },
};

// -- submit, token, health ---------------------------------------------------------------------------

$("submit-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  const error = $("submit-error");
  error.textContent = "";
  const body = {
    instruction: $("instruction").value,
    condition: $("condition").value,
    max_steps: Number($("max-steps").value),
  };
  if ($("reasoner").value) body.reasoner = $("reasoner").value;
  if ($("scene").value.trim()) {
    body.scene = $("scene").value.trim();
    body.seed = Number($("seed").value || 0);
  }
  const response = await api("/v1/episodes", {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  });
  const reply = await response.json().catch(() => ({}));
  if (!response.ok) {
    error.textContent = reply.message || (typeof reply.detail === "string" ? reply.detail : response.statusText);
    return;
  }
  await refreshList();
  select(reply.id);
});

$("token-form").addEventListener("submit", async (e) => {
  e.preventDefault();
  state.token = $("token").value.trim();
  sessionStorage.setItem("pigey_token", state.token);
  $("token-form").hidden = true;
  await openSession();
  refreshList();
  refreshHealth();
  if (state.selected) select(state.selected);
});

async function refreshHealth() {
  try {
    const response = await api("/v1/health");
    if (!response.ok) return;
    const health = await response.json();
    $("health").replaceChildren(
      ...Object.entries(health.services).map(([name, s]) =>
        el(
          "span",
          { class: s.live ? "live" : "down", title: s.error || s.backend || "" },
          `${name}${s.latency_ms !== null ? ` ${s.latency_ms} ms` : ""}`,
        ),
      ),
    );
  } catch (err) {
    /* the next refresh tries again */
  }
}

const wanted = new URLSearchParams(location.search).get("episode");
openSession().then(() => {
  if (wanted) select(wanted);
});
refreshList();
refreshHealth();
setInterval(refreshList, 2000);
setInterval(refreshHealth, 10000);
