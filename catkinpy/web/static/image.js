// Image view (rqt_image_view): the frames of one sensor_msgs/Image topic, as
// JPEG the server encoded once for every page; the newest frame wins.
"use strict";
(() => {
  let image, picker, info;
  let topic = catkinpy.params.get("topic") || "";
  let visible = false;
  let busy = false;
  let waiting = null;       // a frame that came while the last one was decoding
  const shownAt = [];       // display times of the last frames (for the fps figure)
  const stats = catkinpy.stats.image = { shown: 0, latencies: [], header: null };
  const AUTO_SETTLE_MS = 2000;
  let autoChosenAt = null;  // when the page chose the topic itself (none was asked for)

  function choose(name) {
    topic = name;
    if (name) catkinpy.params.set("topic", name); else catkinpy.params.delete("topic");
    if (catkinpy.current) catkinpy.remember();
    stats.shown = 0;
    stats.latencies = [];
    shownAt.length = 0;
    catkinpy.sendWants();
  }

  async function display(data) {
    const cut = data.indexOf("\n");
    const header = JSON.parse(data.slice(0, cut));
    if (header.topic !== topic) return;
    busy = true;
    image.src = "data:image/jpeg;base64," + data.slice(cut + 1);
    try {
      await image.decode();
      const now = Date.now();
      stats.shown += 1;
      stats.header = header;
      stats.latencies.push(now - header.stamp);
      if (stats.latencies.length > 600) stats.latencies.shift();
      shownAt.push(now);
      while (shownAt.length && now - shownAt[0] > 2000) shownAt.shift();
      const fps = shownAt.length > 1 ? (shownAt.length - 1) * 1000 / (now - shownAt[0]) : 0;
      info.textContent = `${header.width}×${header.height} ${header.encoding} · ` +
        `${fps.toFixed(1)} fps shown · topic at ${header.rate.toFixed(1)} Hz`;
    } catch (error) {
      // A newer frame replaced this one before it was decoded.
    }
    busy = false;
    if (waiting) {
      const next = waiting;
      waiting = null;
      display(next);
    }
  }

  function fill(topics) {
    const names = Array.from(picker.options).map((option) => option.value);
    if (topic && !topics.includes(topic)) topics = [topic, ...topics];
    document.getElementById("image-empty").hidden = topics.length > 0;
    if (names.join("\n") !== topics.join("\n")) {
      picker.replaceChildren(...topics.map((name) => new Option(name, name)));
    }
    // No topic asked for: the first image topic. The first lists can be
    // short of topics still being discovered, so for AUTO_SETTLE_MS the
    // choice follows the list's first (a choice of the user's is kept).
    const settling = autoChosenAt !== null && Date.now() - autoChosenAt < AUTO_SETTLE_MS;
    if (topics.length && (!topic || (settling && topics[0] !== topic))) {
      if (autoChosenAt === null) autoChosenAt = Date.now();
      choose(topics[0]);
    }
    picker.value = topic;
  }

  async function save() {
    const saved = document.getElementById("image-saved");
    saved.textContent = "saving…";
    const answer = await catkinpy.post("/api/save", { topic });
    saved.textContent = answer.ok ? `Saved ${answer.path}` : `Not saved: ${answer.error}`;
  }

  catkinpy.view("image", {
    show() { visible = true; },
    hide() { visible = false; },
    wants(isCurrent) { return { image: isCurrent && topic ? topic : null }; },
  });
  catkinpy.on("graph", (data) => fill(JSON.parse(data).images));
  catkinpy.on("frame", (data) => {
    if (!visible) return;
    if (busy) waiting = data; else display(data);
  });

  document.addEventListener("DOMContentLoaded", () => {
    image = document.getElementById("image");
    picker = document.getElementById("image-topic");
    info = document.getElementById("image-info");
    picker.addEventListener("change", () => { autoChosenAt = -Infinity; choose(picker.value); });
    document.getElementById("image-save").addEventListener("click", save);
  });
})();
