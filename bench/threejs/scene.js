// scenes/default.json in three.js r170, as a course would write it:
// MeshPhongMaterial (per-fragment Blinn-Phong), one point and one
// directional light, the directional one casting a 2048x2048 PCF-soft
// shadow map, the same camera, meshes (the plane's, sphere's and
// teapot's tessellations) and textures, 1280x720, no antialiasing. Its
// light units differ from LightLab's (three.js lights physically; the
// constants below are chosen to look alike, not to match pixels): this
// page is for the frame rate. window.lightlabBench: ready, frames drawn.
import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';

const W = 1280, H = 720;
const bench = window.lightlabBench = { ready: false, frames: 0, renderer: '' };
const renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
renderer.setPixelRatio(1);
renderer.setSize(W, H);
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFSoftShadowMap;
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color().setRGB(0.125, 0.25, 0.5, THREE.SRGBColorSpace);  // as LightLab shows it
const camera = new THREE.PerspectiveCamera(45, W / H, 0.1, 100);
camera.position.set(0, 4, 9);
camera.lookAt(0, 0.8, 0);

scene.add(new THREE.AmbientLight(0xffffff, 0.6));
const point = new THREE.PointLight(0xffffff, 2.5, 0, 0.5);
point.position.set(3, 4, 3);
scene.add(point);
const sun = new THREE.DirectionalLight(0xffffff, 1.2);
sun.position.set(5, 5, 2.5);  // towards the light: -direction [-1, -1, -0.5]
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
Object.assign(sun.shadow.camera, { left: -8, right: 8, top: 8, bottom: -8, near: 0.5, far: 30 });
scene.add(sun);

const textures = new THREE.TextureLoader();
const texture = (url) => new Promise((ok, fail) => textures.load(url, (t) => { t.colorSpace = THREE.SRGBColorSpace; ok(t); }, undefined, fail));
const [groundMap, sphereMap] = await Promise.all([texture('/assets/textures/ground.png'), texture('/assets/textures/sphere.png')]);
const phong = (diffuse, specular, map) => new THREE.MeshPhongMaterial({
  color: new THREE.Color(...diffuse), specular: new THREE.Color(...specular), shininess: 20, map });

const ground = new THREE.Mesh(new THREE.PlaneGeometry(12, 12, 8, 8), phong([0.75, 0.75, 0.75], [0.25, 0.25, 0.25], groundMap));
ground.rotation.x = -Math.PI / 2;
ground.receiveShadow = true;
scene.add(ground);
const sphere = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16), phong([0.7, 0.45, 0.25], [0.3, 0.8, 0.3], sphereMap));
sphere.position.set(-1.6, 1, 0);
sphere.rotation.y = THREE.MathUtils.degToRad(30);
sphere.castShadow = sphere.receiveShadow = true;
scene.add(sphere);
const teapot = new THREE.Mesh(new TeapotGeometry(0.7, 8), phong([0.7, 0.45, 0.25], [0.3, 0.8, 0.3], null));
teapot.position.set(1.8, 0.7, 0.2);
teapot.rotation.y = THREE.MathUtils.degToRad(-30);
teapot.castShadow = teapot.receiveShadow = true;
scene.add(teapot);

renderer.setAnimationLoop(() => {
  renderer.render(scene, camera);
  bench.frames++;
  bench.ready = true;
});
