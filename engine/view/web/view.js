// The 3-D scene: the scene message's objects with their poses, and the latest
// tick's device position, proxy, force and contact normals. Units are metres
// throughout, as in the messages.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
// ConvexGeometry imports addons/math/ConvexHull.js, which the server serves too.
import { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';

// Planes are drawn unlit in exactly this colour (docs/view.md), so a
// screenshot can find them.
export const PLANE_COLOR = 0x3c78b4;
const BACKGROUND_COLOR = 0x16181c;
const PLANE_SIZE_M = 1.0;
const GRID_SIZE_M = 0.2;
const GRID_STEP_M = 0.01;
const UNBOUNDED_LENGTH_M = 1.0; // an infinite cylinder is drawn this long
const FORCE_ARROW_M_PER_N = 0.010;
const NORMAL_ARROW_M = 0.02;
const DEVICE_RADIUS_M = 0.003;
const PROXY_RADIUS_M = 0.0015;
const CAMERA_DISTANCE_M = 0.25;
// Looking down on the device at about 30 degrees, from the front right.
const CAMERA_DIRECTION = new THREE.Vector3(0.3, 0.5, 0.8).normalize();
const MAX_CONTACTS = 4;
const SMALLEST_ARROW_M = 0.0003;

const UP = new THREE.Vector3(0, 1, 0);
const PLANE_GEOMETRY_NORMAL = new THREE.Vector3(0, 0, 1);

function vec3(a, fallback = [0, 0, 0]) {
  const v = Array.isArray(a) && a.length === 3 && a.every(Number.isFinite) ? a : fallback;
  return new THREE.Vector3(v[0], v[1], v[2]);
}

function solidMaterial() {
  // Translucent, so the device can be seen inside an object it presses into.
  return new THREE.MeshStandardMaterial({
    color: 0xb8bec8, roughness: 0.65, metalness: 0.0, transparent: true, opacity: 0.6,
  });
}

// ArrowHelper with head sizes that stay readable at millimetre scale.
function makeArrow(color, headLength_m, headWidth_m) {
  const arrow = new THREE.ArrowHelper(UP, new THREE.Vector3(), 0.01, color, headLength_m, headWidth_m);
  arrow.userData.headLength_m = headLength_m;
  arrow.userData.headWidth_m = headWidth_m;
  arrow.visible = false;
  return arrow;
}

function setArrow(arrow, origin, vector, length_m) {
  if (!(length_m > SMALLEST_ARROW_M)) {
    arrow.visible = false;
    return;
  }
  arrow.visible = true;
  arrow.position.copy(origin);
  arrow.setDirection(vector.clone().normalize());
  const head_m = Math.min(arrow.userData.headLength_m, 0.4 * length_m);
  arrow.setLength(length_m, head_m, arrow.userData.headWidth_m);
}

export class SceneView {
  constructor(container, { onError = () => {} } = {}) {
    this.container = container;
    this.onError = onError;
    // preserveDrawingBuffer: screenshots and tests read the canvas back.
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.canvas = this.renderer.domElement;
    container.append(this.canvas);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND_COLOR);
    // Objects are tens of millimetres: a 1 mm near plane keeps depth precise.
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.001, 20);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.frameAt(new THREE.Vector3());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404850, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.3, 1, 0.5);
    this.scene.add(sun);

    this.objects = new THREE.Group();
    this.scene.add(this.objects);
    this.meshCache = new Map(); // mesh_url -> Promise of a loaded template

    this.buildProbe();

    this.sceneName = null;
    this.framed = false;
    this.dirty = true;
    this.frames = 0;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  buildProbe() {
    const deviceGeometry = new THREE.SphereGeometry(DEVICE_RADIUS_M, 32, 16);
    this.device = new THREE.Mesh(deviceGeometry, new THREE.MeshStandardMaterial({ color: 0xe53935, roughness: 0.4 }));
    // A faint copy drawn over everything: the device is under the surface
    // whenever it is in contact, and that is the interesting moment.
    const ghost = new THREE.Mesh(deviceGeometry, new THREE.MeshBasicMaterial({
      color: 0xe53935, transparent: true, opacity: 0.35, depthTest: false, depthWrite: false,
    }));
    ghost.renderOrder = 10;
    this.device.add(ghost);
    // The proxy sits on the surface, inside the device sphere whenever the
    // penetration is small: a small dot drawn over everything stays visible.
    this.proxy = new THREE.Mesh(new THREE.SphereGeometry(PROXY_RADIUS_M, 24, 12),
      new THREE.MeshBasicMaterial({ color: 0x4caf50, depthTest: false, depthWrite: false, transparent: true }));
    this.proxy.renderOrder = 11;
    // Wide-headed force arrow, thin-headed normals: on a flat wall they lie on
    // the same line and both stay visible.
    this.forceArrow = makeArrow(0xffeb3b, 0.004, 0.003);
    this.normalArrows = [];
    for (let i = 0; i < MAX_CONTACTS; i++) this.normalArrows.push(makeArrow(0x00e5ff, 0.003, 0.0012));
    this.device.visible = false;
    this.proxy.visible = false;
    this.scene.add(this.device, this.proxy, this.forceArrow, ...this.normalArrows);
  }

  resize() {
    const width_px = Math.max(1, this.container.clientWidth);
    const height_px = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width_px, height_px, false);
    this.camera.aspect = width_px / height_px;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  frameAt(target) {
    this.controls.target.copy(target);
    this.camera.position.copy(target).addScaledVector(CAMERA_DIRECTION, CAMERA_DISTANCE_M);
    this.camera.lookAt(target);
    this.controls.update();
    this.dirty = true;
  }

  // Rebuilt on every scene message (they come after each material change);
  // the camera is only re-aimed when the scene itself changes.
  setScene(scene) {
    if (scene.name !== this.sceneName) {
      this.sceneName = scene.name;
      this.framed = false;
    }
    for (const child of [...this.objects.children]) {
      this.objects.remove(child);
      child.traverse((node) => {
        if (node.geometry && !node.userData.shared) node.geometry.dispose();
        if (node.material) node.material.dispose();
      });
    }
    for (const object of scene.objects ?? []) {
      try {
        this.objects.add(this.buildObject(object));
      } catch (err) {
        this.onError(`object ${object.index} (${object.name}): cannot draw ${object.shape}: ${err.message}`);
      }
    }
    this.dirty = true;
  }

  buildObject(object) {
    const group = new THREE.Group();
    group.name = object.name;
    group.position.copy(vec3(object.position_m));
    const q = Array.isArray(object.orientation_xyzw) ? object.orientation_xyzw : [0, 0, 0, 1];
    group.quaternion.set(q[0], q[1], q[2], q[3]).normalize();

    switch (object.shape) {
      case 'plane': {
        // The plane passes through the object's origin with its normal in the
        // object frame.
        const normal = vec3(object.normal, [0, 1, 0]).normalize();
        const floor = new THREE.Mesh(new THREE.PlaneGeometry(PLANE_SIZE_M, PLANE_SIZE_M),
          new THREE.MeshBasicMaterial({
            color: PLANE_COLOR, side: THREE.DoubleSide,
            // pushed back in depth so the grid on it never flickers
            polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
          }));
        floor.quaternion.setFromUnitVectors(PLANE_GEOMETRY_NORMAL, normal);
        const grid = new THREE.GridHelper(GRID_SIZE_M, Math.round(GRID_SIZE_M / GRID_STEP_M), 0x6a9cd0, 0x5489bf);
        grid.quaternion.setFromUnitVectors(UP, normal);
        group.add(floor, grid);
        break;
      }
      case 'box': {
        const h = vec3(object.half_extents_m);
        group.add(new THREE.Mesh(new THREE.BoxGeometry(2 * h.x, 2 * h.y, 2 * h.z), solidMaterial()));
        break;
      }
      case 'sphere':
        group.add(new THREE.Mesh(new THREE.SphereGeometry(object.radius_m, 48, 24), solidMaterial()));
        break;
      case 'cylinder': {
        const unbounded = !Number.isFinite(object.length_m);
        const length_m = unbounded ? UNBOUNDED_LENGTH_M : object.length_m;
        // CylinderGeometry is along y, as the engine's cylinders are.
        group.add(new THREE.Mesh(
          new THREE.CylinderGeometry(object.radius_m, object.radius_m, length_m, 64, 1, unbounded),
          solidMaterial()));
        break;
      }
      case 'capsule':
        // length_m is the cylindrical part, as CapsuleGeometry's height is.
        group.add(new THREE.Mesh(new THREE.CapsuleGeometry(object.radius_m, object.length_m ?? 0, 12, 48),
          solidMaterial()));
        break;
      case 'convex_hull': {
        const points = (object.points_m ?? []).map((p) => vec3(p));
        if (points.length < 4) throw new Error(`a hull needs at least 4 points, got ${points.length}`);
        group.add(new THREE.Mesh(new ConvexGeometry(points), solidMaterial()));
        break;
      }
      case 'mesh':
        this.addMesh(group, object);
        break;
      default:
        throw new Error('unknown shape');
    }
    return group;
  }

  // Meshes arrive asynchronously; the object's group (and pose) exists at once.
  addMesh(group, object) {
    if (!object.mesh_url) throw new Error('no mesh_url');
    const key = `${object.mesh_url} ${object.mesh_format}`;
    if (!this.meshCache.has(key)) this.meshCache.set(key, this.loadMesh(object.mesh_url, object.mesh_format));
    this.meshCache.get(key).then((geometries) => {
      const scaled = new THREE.Group();
      scaled.scale.setScalar(Number.isFinite(object.mesh_scale) ? object.mesh_scale : 1);
      for (const geometry of geometries) {
        const mesh = new THREE.Mesh(geometry, solidMaterial());
        mesh.userData.shared = true; // the cache owns the geometry
        scaled.add(mesh);
      }
      group.add(scaled);
      this.dirty = true;
    }).catch((err) => {
      this.meshCache.delete(key);
      this.onError(`object ${object.index} (${object.name}): cannot load mesh ${object.mesh_url}: ${err.message}`);
    });
  }

  async loadMesh(url, format) {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const kind = String(format ?? '').toLowerCase().replace(/^\./, '');
    let geometries;
    if (kind === 'stl') {
      geometries = [new STLLoader().parse(await response.arrayBuffer())];
    } else if (kind === 'obj') {
      const group = new OBJLoader().parse(await response.text());
      geometries = [];
      group.traverse((node) => { if (node.isMesh) geometries.push(node.geometry); });
    } else {
      throw new Error(`unknown mesh_format ${JSON.stringify(format)}`);
    }
    for (const geometry of geometries) {
      if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
    }
    return geometries;
  }

  update(tick) {
    const position = vec3(tick.position_m);
    if (!this.framed) {
      this.frameAt(position);
      this.framed = true;
    }
    this.device.visible = true;
    this.device.position.copy(position);
    this.proxy.visible = Array.isArray(tick.proxy_m);
    if (this.proxy.visible) this.proxy.position.copy(vec3(tick.proxy_m));

    const force = vec3(tick.force_N);
    setArrow(this.forceArrow, position, force, force.length() * FORCE_ARROW_M_PER_N);

    const contacts = Array.isArray(tick.contacts) ? tick.contacts : [];
    this.normalArrows.forEach((arrow, i) => {
      const c = contacts[i];
      if (c) setArrow(arrow, vec3(c.point_m), vec3(c.normal, [0, 1, 0]), NORMAL_ARROW_M);
      else arrow.visible = false;
    });
    this.renderedSeq = tick.seq;
    this.dirty = true;
  }

  // Called once per animation frame; draws only when something changed.
  render() {
    if (!this.dirty) return;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    this.frames++;
    // Lets a test see that the canvas holds a frame with a tick in it.
    this.canvas.dataset.frames = String(this.frames);
    if (this.renderedSeq !== undefined) this.canvas.dataset.renderedSeq = String(this.renderedSeq);
  }
}
