// The 3-D view: each object's mesh deformed by its latest modal amplitudes on the client
// (positions X + sum_k Phi_k q_k in the body frame, the rigid motion p_WB, q_WB as the mesh's
// transform), coloured by owning node; the floor (the plane z = 0 of the scenes, z up); the
// tracked sensors at their predicted poses; sound events flash their instrument.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { deformBody } from './world.js';

const FLASH_MS = 180;
const SOFTWARE_FPS = 8;
// A software rasterizer draws one pixel per SOFTWARE_PIXEL_RATIO^-2 CSS pixels: a frame of the
// drum page at 960 x 600 held the page's thread 40-50 ms at one, 17-22 ms at a half (the sound's
// messages and the pointer's samples wait behind it).
const SOFTWARE_PIXEL_RATIO = 0.5;

// The WebGL renderer's name says whether the browser draws in software.
export function isSoftwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl');
  if (!gl) return true;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

// One colour per node id, far apart in hue for neighbouring ids (golden-angle steps).
export function nodeColor(node) {
  if (!node) return new THREE.Color(0x8a8f98);
  return new THREE.Color().setHSL(((node - 1) * 0.381966) % 1, 0.7, 0.55);
}

export class SceneView {
  constructor(canvas, world) {
    this.world = world;
    this.canvas = canvas;
    // On a software rasterizer (SwiftShader, llvmpipe: a machine without a GPU, a headless
    // browser) every pixel costs CPU time that the page's own thread then waits for: no
    // multisampling, SOFTWARE_PIXEL_RATIO, and at most SOFTWARE_FPS frames per second.
    this.software = isSoftwareRenderer();
    this.minFrameMs = this.software ? 1000 / SOFTWARE_FPS : 0;
    this.lastRenderMs = -Infinity;
    this.dirty = true;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software });
    this.renderer.setPixelRatio(this.software ? SOFTWARE_PIXEL_RATIO : window.devicePixelRatio);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1d2129);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(1.4, -1.6, 1.1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0, 0.1);
    this.controls.update();
    // The camera is framed on the objects as they appear, until the user moves it.
    this.framedCount = 0;
    this.userMoved = false;
    this.controls.addEventListener('start', () => { this.userMoved = true; });
    this.controls.addEventListener('change', () => { this.dirty = true; });

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);

    // The floor: z = 0, a plane with a 10 cm grid.
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(10, 10),
      new THREE.MeshStandardMaterial({ color: 0x3a404c, roughness: 0.95 }));
    floor.position.z = -0.0005;
    this.scene.add(floor);
    const grid = new THREE.GridHelper(10, 100, 0x5b6475, 0x4a5160);
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid);

    this.meshes = new Map();    // object id -> {mesh, geometry, body, model, material, owner}
    this.sensorMarkers = new Map();
    this.flashes = new Map();   // object id -> flash end (ms)
    this.selected = 0;
    this.raycaster = new THREE.Raycaster();
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  // Device pixels per CSS pixel (e.g. 1 for a sharp screenshot on a software renderer).
  setPixelRatio(r) {
    this.renderer.setPixelRatio(r);
    this.resize();
  }

  resize() {
    const w = this.canvas.clientWidth || 1;
    const h = this.canvas.clientHeight || 1;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  meshFor(e) {
    let m = this.meshes.get(e.id);
    if (m && m.model === e.model) return m;
    if (m) {
      this.scene.remove(m.mesh);
      m.geometry.dispose();
      m.material.dispose();
    }
    const geometry = new THREE.BufferGeometry();
    const body = new Float32Array(e.model.vertices.length);
    geometry.setAttribute('position', new THREE.BufferAttribute(body, 3).setUsage(THREE.DynamicDrawUsage));
    geometry.setIndex(e.model.indices);
    const material = new THREE.MeshStandardMaterial({ color: nodeColor(0), roughness: 0.6, metalness: 0.05 });
    const mesh = new THREE.Mesh(geometry, material);
    mesh.userData.objectId = e.id;
    this.scene.add(mesh);
    m = { mesh, geometry, body, model: e.model, material, owner: -1, lastStep: -1n, lastEpoch: -1 };
    this.meshes.set(e.id, m);
    return m;
  }

  // Brings the meshes to the world's latest states (when not paused) and draws, if anything
  // changed and the frame-rate cap allows.
  update(nowMs, paused) {
    if (nowMs - this.lastRenderMs < this.minFrameMs) return;
    if (!paused) {
      for (const e of this.world.objects.values()) {
        if (!e.model || !e.state) continue;
        const m = this.meshFor(e);
        const s = e.state;
        if (s.step !== m.lastStep || s.epoch !== m.lastEpoch) {
          deformBody(e.model, s.modes, m.body);
          m.geometry.attributes.position.needsUpdate = true;
          m.geometry.computeVertexNormals();
          m.geometry.computeBoundingSphere();
          m.mesh.position.set(s.p_WB[0], s.p_WB[1], s.p_WB[2]);
          m.mesh.quaternion.set(s.q_WB[1], s.q_WB[2], s.q_WB[3], s.q_WB[0]).normalize();
          m.lastStep = s.step;
          m.lastEpoch = s.epoch;
          this.dirty = true;
        }
        if (m.owner !== e.owner) {
          m.material.color.copy(nodeColor(e.owner));
          m.owner = e.owner;
          this.dirty = true;
        }
      }
      if (this.updateSensors()) this.dirty = true;
      for (const s of this.world.takeDueSounds(BigInt(Math.round(nowMs)) * 1000000n)) {
        this.flashes.set(s.object_id, nowMs + FLASH_MS);
      }
    }
    for (const [id, m] of this.meshes) {
      const flashing = (this.flashes.get(id) ?? 0) > nowMs;
      const look = flashing ? 'flash' : id === this.selected ? 'selected' : '';
      if (m.look === look) continue;
      m.material.emissive.setHex(flashing ? 0xfff2a8 : look === 'selected' ? 0x3a3a3a : 0x000000);
      m.material.emissiveIntensity = flashing ? 1.2 : 1;
      m.look = look;
      this.dirty = true;
    }
    if (!this.userMoved && this.meshes.size !== this.framedCount) this.frame();
    if (!this.dirty) return;
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
    this.lastRenderMs = nowMs;
  }

  // Moves the sensor markers; true if any moved.
  updateSensors() {
    let moved = false;
    for (const [id, p] of this.world.sensors) {
      let marker = this.sensorMarkers.get(id);
      if (!marker) {
        marker = new THREE.Group();
        const ball = new THREE.Mesh(new THREE.SphereGeometry(0.012, 16, 12),
          new THREE.MeshStandardMaterial({ color: 0xff5a36, emissive: 0x501000 }));
        marker.add(ball);
        marker.add(new THREE.AxesHelper(0.05));
        this.scene.add(marker);
        this.sensorMarkers.set(id, marker);
      }
      if (marker.userData.pose === p) continue;
      marker.userData.pose = p;
      moved = true;
      marker.position.set(p.position[0], p.position[1], p.position[2]);
      if (p.has_orientation) {
        const [w, x, y, z] = p.orientation;
        marker.quaternion.set(x, y, z, w).normalize();
      }
    }
    return moved;
  }

  // Frames the camera on the objects drawn.
  frame() {
    const box = new THREE.Box3();
    for (const m of this.meshes.values()) box.expandByObject(m.mesh);
    if (box.isEmpty()) return;
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.2);
    this.controls.target.copy(center);
    const dir = new THREE.Vector3(0.62, -0.72, 0.55).normalize();
    this.camera.position.copy(center).addScaledVector(dir, radius / Math.sin(THREE.MathUtils.degToRad(22)) * 1.05);
    this.controls.update();
    this.framedCount = this.meshes.size;
  }

  // The object under a click on the canvas, or 0.
  pick(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const hits = this.raycaster.intersectObjects([...this.meshes.values()].map((m) => m.mesh), false);
    return hits.length ? hits[0].object.userData.objectId : 0;
  }
}
