// The 3D view of `blk serve`: a hex mesh's boundary faces coloured by
// patch, the sub-block edges (singular ones red), orbit controls and a
// clipping plane. Bundled by `npm run build` into dist/viewer.js as the
// global `BlkViewer`.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const PALETTE = [0x4e79a7, 0xf28e2b, 0x59a14f, 0xe15759, 0x76b7b2, 0xedc948, 0xb07aa1, 0xff9da7, 0x9c755f, 0xbab0ac];

export function create(container) {
  // No multisampling on the canvas: in software GL (a machine without a
  // GPU) it doubles a frame. Every change is drawn at once without it, and
  // once the view is still for a moment it is drawn again through a
  // multisampled target (`fine`), so a settled picture is smooth.
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.localClippingEnabled = true;
  renderer.setClearColor(0xfafafa);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 1e-3, 1e6);
  const controls = new OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.9);
  camera.add(sun);
  sun.position.set(1, 2, 3);
  scene.add(camera);
  const clip = new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0);
  let group = null, clipping = false, bounds = null, fitted = null;

  let shape = "";
  /// The canvas to the container's size (a resize clears the drawing
  /// buffer: only when the size changed).
  function size() {
    const w = container.clientWidth || 400, h = container.clientHeight || 300;
    if (shape === `${w}x${h}`) return;
    shape = `${w}x${h}`;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = "100%";
    renderer.domElement.style.height = "100%";
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  // the multisampled target and the screen-filling quad that copies it
  let target = null, fineTimer = 0;
  const copyCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  const copyMaterial = new THREE.MeshBasicMaterial({ depthTest: false, depthWrite: false });
  const copyScene = new THREE.Scene();
  copyScene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), copyMaterial));
  function render() {
    renderer.setRenderTarget(null);
    renderer.render(scene, camera);
    clearTimeout(fineTimer);
    fineTimer = setTimeout(fine, 250);
  }
  function fine() {
    const w = renderer.domElement.width, h = renderer.domElement.height;
    if (!target || target.width !== w || target.height !== h) {
      if (target) target.dispose();
      // half floats: the target holds linear colour, 8 bits would band
      target = new THREE.WebGLRenderTarget(w, h, { samples: 4, type: THREE.HalfFloatType });
      copyMaterial.map = target.texture;
      copyMaterial.needsUpdate = true;
    }
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    renderer.render(copyScene, copyCamera);
  }
  let quiet = false;   // placing the camera for a show that renders itself
  controls.addEventListener("change", () => { if (!quiet) render(); });
  new ResizeObserver(() => { size(); render(); }).observe(container);

  /// data: {positions: Float32Array [x, y, z, …], patches: [{name, kind,
  /// quads: Uint16Array or Uint32Array [a, b, c, d, …]}], edges: [[i, j, …],
  /// …], singular: [[…], …]}
  function show(data) {
    if (group) { scene.remove(group); group.traverse((o) => { o.geometry && o.geometry.dispose(); }); }
    group = new THREE.Group();
    // one buffer of points for every patch and line set (uploaded once)
    const position = new THREE.BufferAttribute(data.positions, 3);
    const legend = [];
    data.patches.forEach((p, k) => {
      const quads = p.quads, idx = new quads.constructor((quads.length >> 2) * 6);
      for (let q = 0, i = 0; q + 3 < quads.length; q += 4, i += 6) {
        idx[i] = quads[q]; idx[i + 1] = quads[q + 1]; idx[i + 2] = quads[q + 2];
        idx[i + 3] = quads[q]; idx[i + 4] = quads[q + 2]; idx[i + 5] = quads[q + 3];
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", position);
      g.setIndex(new THREE.BufferAttribute(idx, 1));
      const colour = PALETTE[k % PALETTE.length];
      const m = new THREE.MeshLambertMaterial({
        // flat: each face lit by its own plane (the cells show, and no
        // vertex normals to compute on every redraw)
        color: colour, side: THREE.FrontSide, flatShading: true, clippingPlanes: [clip],
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
      });
      group.add(new THREE.Mesh(g, m));
      legend.push({ name: p.name, kind: p.kind, faces: quads.length / 4, colour: "#" + colour.toString(16).padStart(6, "0") });
    });
    const wide = data.positions.length / 3 > 65535;
    const lines = (runs, colour) => {
      let n = 0;
      for (const run of runs) n += 2 * Math.max(run.length - 1, 0);
      const seg = wide ? new Uint32Array(n) : new Uint16Array(n);
      let at = 0;
      for (const run of runs) for (let i = 0; i + 1 < run.length; i++) { seg[at++] = run[i]; seg[at++] = run[i + 1]; }
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", position);
      g.setIndex(new THREE.BufferAttribute(seg, 1));
      group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: colour, clippingPlanes: [clip] })));
    };
    lines(data.edges || [], 0x202020);
    lines(data.singular || [], 0xd00000);
    scene.add(group);
    const box = new THREE.Box3().setFromBufferAttribute(position);
    const same = bounds && bounds.equals(box);
    bounds = box;
    // one frame per show (each costs a whole raster in software GL)
    if (!same) place();
    placeClip(clipping, lastClip);
    size();
    render();
    return legend;
  }

  function fit() { place(); render(); }
  function place() {
    if (!bounds) return;
    const c = bounds.getCenter(new THREE.Vector3());
    const r = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 1e-9);
    controls.target.copy(c);
    camera.position.copy(c).add(new THREE.Vector3(1.2, 0.9, 1.6).normalize().multiplyScalar(r * 2.8));
    camera.near = r / 100; camera.far = r * 100;
    camera.updateProjectionMatrix();
    quiet = true;
    controls.update();
    quiet = false;
    fitted = true;
  }

  let lastClip = 0.5;
  /// The plane x = x0 + t (x1 − x0) cuts the mesh away on its +x side.
  function setClip(on, t) { placeClip(on, t); render(); }
  function placeClip(on, t) {
    clipping = on; lastClip = t;
    // the boundary faces point out: from outside only their front sides
    // can be seen (culling the rest saves a third of a software-GL
    // frame); a cut shows the far side's insides too
    if (group) group.traverse((o) => { if (o.isMesh) o.material.side = on ? THREE.DoubleSide : THREE.FrontSide; });
    if (!bounds) return;
    const x = bounds.min.x + t * (bounds.max.x - bounds.min.x);
    clip.constant = on ? x : 1e30;
  }
  size();
  return { show, fit, setClip, canvas: renderer.domElement, render };
}
