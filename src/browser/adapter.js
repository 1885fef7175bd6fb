// The adapter of candela's pages, and its name as their reports give it: the vendor and the
// architecture, the description where there is one, and the browser's version.
async function candelaAdapter() {
  if (!navigator.gpu) throw new Error("this browser has no navigator.gpu (WebGPU is off)");
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error("navigator.gpu.requestAdapter() gave no adapter");
  const info = adapter.info ?? {};
  const chrome = navigator.userAgent.match(/Chrome\/(\d+)/);
  const name = [info.vendor, info.architecture].filter((s) => s).join(" / ") || "unknown adapter";
  const described = info.description ? `${name}, ${info.description}` : name;
  return { adapter, info, name: `${described} (WebGPU in Chrome ${chrome ? chrome[1] : "?"})` };
}
