// The lecture's cube with its lamp and its animated waves in plain WebGPU, drawn with candela's
// composed shaders as candela-render draws them: the same meshes, uniform bytes, bind groups,
// pipeline state and camera. scenes.js is generated (`cargo run -- generate`).
//
// URL parameters: scene=basic_lighting|waves, size=WxH, t=seconds (a still frame at that time),
// present=copy (draw through a 2D canvas, for browsers that cannot present a WebGPU one),
// terms=ambient+diffuse+specular (or none), shading=phong|gouraud, and capture, which draws one
// frame into a texture of the canvas's format and posts its pixels (RGBA, rows top to bottom)
// to /capture for candela's test.
import { scenes, shaders, meshes, layouts, framedAspect, basicShininess } from "./scenes.js";

const params = new URLSearchParams(location.search);
const canvas = document.getElementById("view");
const $ = (id) => document.getElementById(id);

// The orbit camera of candela-render (camera.rs): yaw about y, pitch, distance to the target.
function eye(c) {
  const cp = Math.cos(c.pitch);
  return [
    c.target[0] + c.distance * Math.sin(c.yaw) * cp,
    c.target[1] + c.distance * Math.sin(c.pitch),
    c.target[2] + c.distance * Math.cos(c.yaw) * cp,
  ];
}
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize = (a) => { const l = Math.hypot(...a); return [a[0] / l, a[1] / l, a[2] / l]; };
// Column-major 4x4 matrices, as WGSL's mat4x4<f32> is laid out.
function lookAt(from, to, up) {
  const f = normalize(sub(to, from));
  const s = normalize(cross(f, up));
  const u = cross(s, f);
  return [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
    -dot(s, from), -dot(u, from), dot(f, from), 1];
}
// Right-handed, depth in [0, 1]; a viewport narrower than 4:3 keeps a 4:3 one's horizontal view.
function perspective(fovY, aspect, near, far) {
  if (aspect < framedAspect) fovY = 2 * Math.atan(Math.tan(fovY / 2) * framedAspect / aspect);
  const h = Math.cos(fovY / 2) / Math.sin(fovY / 2);
  const r = far / (near - far);
  return [h / aspect, 0, 0, 0, 0, h, 0, 0, 0, 0, r, -1, 0, 0, r * near, 0];
}
function multiply(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    for (let k = 0; k < 4; k++) out[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  }
  return out;
}
// 2t reduced to [-pi, pi], as candela::phase.
function phase(t) {
  const tau = 2 * Math.PI;
  const a = (((2 * t) % tau) + tau) % tau;
  return a > Math.PI ? a - tau : a;
}
// A uniform's bytes, members written at the offsets naga's layouter gives.
function pack(layout, members) {
  const bytes = new ArrayBuffer(Math.ceil(layout.size / 16) * 16);
  const floats = new Float32Array(bytes);
  for (const [name, value] of Object.entries(members)) {
    floats.set(Array.isArray(value) ? value : [value], layout.members[name] / 4);
  }
  return bytes;
}

async function main() {
  if (!navigator.gpu) throw new Error("this browser has no WebGPU (navigator.gpu)");
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error("no WebGPU adapter");
  const device = await adapter.requestDevice();
  const info = adapter.info ?? {};
  $("adapter").textContent = `adapter: ${[info.vendor, info.architecture].filter((s) => s).join(" / ")}`;
  const capture = params.has("capture");
  if (capture) document.body.classList.add("capture");
  const [width, height] = (params.get("size") ?? "800x600").split("x").map(Number);
  canvas.width = width;
  canvas.height = height;
  const format = navigator.gpu.getPreferredCanvasFormat();
  // A capture, and present=copy, draw into a texture of the canvas's format and size and read
  // it back: a browser without a GPU may have no way to present a WebGPU canvas (Chromium on
  // SwiftShader shows it blank), while a 2D canvas always shows.
  const copied = capture || params.get("present") === "copy";
  const context = copied ? null : canvas.getContext("webgpu");
  context?.configure({ device, format, alphaMode: "opaque" });
  const offscreen = copied
    ? device.createTexture({ size: [width, height], format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC })
    : null;
  const canvas2d = copied && !capture ? canvas.getContext("2d") : null;
  // The texture's pixels as RGBA rows, top to bottom.
  async function readPixels(texture) {
    const row = Math.ceil(4 * width / 256) * 256;
    const readback = device.createBuffer({ size: row * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const encoder = device.createCommandEncoder();
    encoder.copyTextureToBuffer({ texture }, { buffer: readback, bytesPerRow: row }, [width, height]);
    device.queue.submit([encoder.finish()]);
    await readback.mapAsync(GPUMapMode.READ);
    const data = new Uint8Array(readback.getMappedRange());
    const rgba = new Uint8ClampedArray(4 * width * height);
    const bgra = format === "bgra8unorm";
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const from = y * row + 4 * x, to = 4 * (y * width + x);
        rgba[to] = data[from + (bgra ? 2 : 0)];
        rgba[to + 1] = data[from + 1];
        rgba[to + 2] = data[from + (bgra ? 0 : 2)];
        rgba[to + 3] = data[from + 3];
      }
    }
    readback.destroy();
    return rgba;
  }

  // candela-render's bind groups: the frame's (camera, light) and each object's (material,
  // model, wave), every binding a uniform seen by both stages.
  const visibility = GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT;
  const groupLayout = (n) => device.createBindGroupLayout({
    entries: [...Array(n).keys()].map((binding) => ({ binding, visibility, buffer: {} })),
  });
  const frameLayout = groupLayout(2);
  const objectLayout = groupLayout(3);
  const pipelineLayout = device.createPipelineLayout({ bindGroupLayouts: [frameLayout, objectLayout] });
  // The buffers of the setting being made, destroyed when the next one replaces it.
  let made = [];
  const uniform = (bytes) => {
    const size = Math.max(16, Math.ceil(bytes.byteLength / 16) * 16);
    const buffer = device.createBuffer({ size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    made.push(buffer);
    const padded = new Uint8Array(size);
    padded.set(new Uint8Array(bytes));
    device.queue.writeBuffer(buffer, 0, padded);
    return buffer;
  };
  const pipelines = new Map();
  async function pipeline(name, kind) {
    if (pipelines.has(name)) return pipelines.get(name);
    const module = device.createShaderModule({ code: shaders[name], label: name });
    const messages = (await module.getCompilationInfo()).messages.filter((m) => m.type === "error");
    if (messages.length) throw new Error(`${name}: ${messages.map((m) => `${m.lineNum}: ${m.message}`).join("; ")}`);
    // The surface reads grid points; the lit object positions and normals; the lamp the same
    // buffer's positions.
    const attributes = kind === "surface"
      ? [{ shaderLocation: 0, offset: 0, format: "float32x2" }]
      : kind === "lamp"
        ? [{ shaderLocation: 0, offset: 0, format: "float32x3" }]
        : [{ shaderLocation: 0, offset: 0, format: "float32x3" }, { shaderLocation: 1, offset: 12, format: "float32x3" }];
    const made = await device.createRenderPipelineAsync({
      layout: pipelineLayout,
      vertex: { module, entryPoint: "vs_main", buffers: [{ arrayStride: kind === "surface" ? 8 : 24, attributes }] },
      fragment: { module, entryPoint: "fs_main", targets: [{ format }] },
      primitive: { topology: "triangle-list" },
      depthStencil: { format: "depth32float", depthWriteEnabled: true, depthCompare: "less" },
    });
    pipelines.set(name, made);
    return made;
  }
  const meshBuffers = new Map();
  function mesh(name) {
    if (meshBuffers.has(name)) return meshBuffers.get(name);
    const m = meshes[name];
    const make = (data, usage) => {
      const buffer = device.createBuffer({ size: Math.max(16, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(buffer, 0, data);
      return buffer;
    };
    const vertices = make(new Float32Array(m.vertices), GPUBufferUsage.VERTEX);
    const indices = m.indices.length ? make(new Uint32Array(m.indices), GPUBufferUsage.INDEX) : null;
    const made = { vertices, indices, count: m.indices.length || m.vertices.length / (m.stride / 4) };
    meshBuffers.set(name, made);
    return made;
  }

  const state = {
    scene: params.get("scene") ?? "basic_lighting",
    camera: null,
    // "+" reads as a space in a query: either separates the terms.
    terms: new Set((params.get("terms") ?? "ambient+diffuse+specular").split(/[+ ,]/).filter((t) => t && t !== "none")),
    shininess: basicShininess,
    gouraud: params.get("shading") === "gouraud",
    playing: !params.has("t"),
    time: Number(params.get("t") ?? 0),
  };
  const cameraBuffer = device.createBuffer({ size: Math.ceil(layouts.Camera.size / 16) * 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  const waveBuffer = device.createBuffer({ size: 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  let drawn = null;

  // The objects of the current setting, their uniforms written and bind groups made.
  async function setting() {
    const scene = scenes[state.scene];
    const key = state.scene === "waves"
      ? (state.gouraud ? "gouraud" : "phong")
      : (["ambient", "diffuse", "specular"].filter((t) => state.terms.has(t)).join("+") || "none");
    const chosen = scene.settings[key];
    const light = uniform(new Uint8Array(chosen.light).buffer);
    const frame = device.createBindGroup({
      layout: frameLayout,
      entries: [{ binding: 0, resource: { buffer: cameraBuffer } }, { binding: 1, resource: { buffer: light } }],
    });
    const objects = [];
    for (const object of chosen.objects) {
      const material = new Uint8Array(object.material);
      if (state.scene === "basic_lighting" && object.pipeline !== "lamp") {
        new DataView(material.buffer).setFloat32(layouts.Material.members.shininess, state.shininess, true);
      }
      objects.push({
        pipeline: await pipeline(object.shader, object.pipeline),
        mesh: mesh(object.mesh),
        group: device.createBindGroup({
          layout: objectLayout,
          entries: [uniform(material.buffer), uniform(new Uint8Array(object.model).buffer), waveBuffer]
            .map((buffer, binding) => ({ binding, resource: { buffer } })),
        }),
      });
    }
    $("title").textContent = scene.title;
    const buffers = made;
    made = [];
    return { scene, frame, objects, buffers };
  }

  let depth = null;
  function frame() {
    const { scene, objects } = drawn;
    const aspect = canvas.width / canvas.height;
    const c = state.camera;
    const from = eye(c);
    const view = lookAt(from, c.target, [0, 1, 0]);
    const viewProj = multiply(perspective(c.fovY, aspect, 0.1, 100), view);
    device.queue.writeBuffer(cameraBuffer, 0, pack(layouts.Camera, { view_proj: viewProj, view, position: from }));
    device.queue.writeBuffer(waveBuffer, 0, pack(layouts.Wave, { phase: phase(state.time) }));
    if (!depth || depth.width !== canvas.width || depth.height !== canvas.height) {
      depth = device.createTexture({ size: [canvas.width, canvas.height], format: "depth32float", usage: GPUTextureUsage.RENDER_ATTACHMENT });
    }
    const target = offscreen ?? context.getCurrentTexture();
    const encoder = device.createCommandEncoder();
    const [r, g, b, a] = scene.clear;
    const pass = encoder.beginRenderPass({
      colorAttachments: [{ view: target.createView(), loadOp: "clear", storeOp: "store", clearValue: { r, g, b, a } }],
      depthStencilAttachment: { view: depth.createView(), depthLoadOp: "clear", depthClearValue: 1, depthStoreOp: "store" },
    });
    pass.setBindGroup(0, drawn.frame);
    for (const o of objects) {
      pass.setPipeline(o.pipeline);
      pass.setBindGroup(1, o.group);
      pass.setVertexBuffer(0, o.mesh.vertices);
      if (o.mesh.indices) {
        pass.setIndexBuffer(o.mesh.indices, "uint32");
        pass.drawIndexed(o.mesh.count);
      } else {
        pass.draw(o.mesh.count);
      }
    }
    pass.end();
    device.queue.submit([encoder.finish()]);
    return target;
  }

  async function show() {
    state.camera = structuredClone(scenes[state.scene].camera);
    if (drawn) await replace();
    else drawn = await setting();
    $("basic").hidden = state.scene !== "basic_lighting";
    $("waves").hidden = state.scene !== "waves";
  }
  await show();

  if (capture) {
    const rgba = await readPixels(frame());
    const adapterName = encodeURIComponent([info.vendor, info.architecture].join(" / "));
    await fetch(`/capture?format=${format}&adapter=${adapterName}`, { method: "POST", body: rgba });
    return;
  }

  // The lecture's controls.
  const sync = () => {
    for (const t of ["ambient", "diffuse", "specular"]) $(t).checked = state.terms.has(t);
    $("shininess").value = Math.log2(state.shininess);
    $("shininess-value").textContent = state.shininess;
    $("playing").checked = state.playing;
    $("gouraud").checked = state.gouraud;
    $("scene").value = state.scene;
  };
  const replace = async () => {
    const old = drawn;
    drawn = await setting();
    // The queue keeps what a submitted frame still reads alive.
    old.buffers.forEach((b) => b.destroy());
  };
  const rebuild = async () => { await replace(); sync(); };
  for (const t of ["ambient", "diffuse", "specular"]) {
    $(t).onchange = () => { $(t).checked ? state.terms.add(t) : state.terms.delete(t); rebuild(); };
  }
  $("shininess").oninput = () => { state.shininess = 2 ** Number($("shininess").value); rebuild(); };
  $("playing").onchange = () => { state.playing = $("playing").checked; };
  $("gouraud").onchange = () => { state.gouraud = $("gouraud").checked; rebuild(); };
  $("scene").onchange = async () => { state.scene = $("scene").value; await show(); sync(); };
  addEventListener("keydown", (e) => {
    const toggle = { a: "ambient", d: "diffuse", s: "specular" }[e.key];
    if (toggle) { state.terms.has(toggle) ? state.terms.delete(toggle) : state.terms.add(toggle); rebuild(); }
    if (e.key === "g") { state.gouraud = !state.gouraud; rebuild(); }
    if (e.key === " ") { state.playing = !state.playing; sync(); e.preventDefault(); }
  });
  let dragging = null;
  canvas.onpointerdown = (e) => { dragging = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); };
  canvas.onpointerup = () => { dragging = null; };
  canvas.onpointermove = (e) => {
    if (!dragging) return;
    state.camera.yaw -= (e.clientX - dragging[0]) * 0.01;
    state.camera.pitch = Math.min(1.5, Math.max(-1.5, state.camera.pitch + (e.clientY - dragging[1]) * 0.01));
    dragging = [e.clientX, e.clientY];
  };
  canvas.onwheel = (e) => {
    state.camera.distance = Math.min(80, Math.max(0.2, state.camera.distance * 0.9 ** (-Math.sign(e.deltaY))));
    e.preventDefault();
  };
  sync();
  let last = performance.now();
  const loop = async (now) => {
    if (state.playing) state.time += (now - last) / 1000;
    last = now;
    const target = frame();
    if (canvas2d) canvas2d.putImageData(new ImageData(await readPixels(target), width, height), 0, 0);
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}

main().catch((e) => {
  document.body.insertAdjacentHTML("afterbegin", `<pre style="color:#f88">${e.message}</pre>`);
  if (params.has("capture")) fetch("/capture-failed", { method: "POST", body: e.message });
});
