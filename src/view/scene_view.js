// The 3D view of one page's data (docs/viewer.md), shared by the trajectory page and the tuning
// report: the robot's collision shapes, the objects, the task targets, the grasp centre's path
// and the contacts, drawn into `container` and posed frame by frame from the data alone (every
// pose is nidplan's, computed by its kinematics or its physics).
function nidplanSceneView(data, container) {
  "use strict";
  const frames = data.frames;
  const last = frames.length - 1;
  const colours = { robot: 0xe0892b, target: 0x3a9d4a, obstacle: 0x3b6fc2, support: 0x9c7a55,
                    held: 0x8a4fbf, contact: 0xd0202a, path: 0x111111, goal: 0xe6b800 };
  const background = 0xeef1f4;

  // ---- the scene graph: one group per posed link, its shapes inside at their origins
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(background);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1.5, -2.0, 3.0);
  scene.add(sun);

  function geometry(shape) {
    const s = shape.size;
    if (shape.kind === "box") return new THREE.BoxBufferGeometry(s[0], s[1], s[2]);
    if (shape.kind === "sphere") return new THREE.SphereBufferGeometry(s[0], 20, 14);
    if (shape.kind === "mesh") {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(shape.vertices, 3));
      g.setIndex(shape.triangles);
      g.computeVertexNormals();
      return g;
    }
    // three.js's cylinders stand along y, URDF's and nidplan's along z
    const g = new THREE.CylinderBufferGeometry(s[0], s[0], s[1], 24);
    g.rotateX(Math.PI / 2);
    return g;
  }
  function setPose(object, a, i) {
    object.position.set(a[i], a[i + 1], a[i + 2]);
    object.quaternion.set(a[i + 3], a[i + 4], a[i + 5], a[i + 6]);
  }

  const linkGroups = [];       // in the order of data.robot.posed
  const groupOfLink = {};
  data.robot.posed.forEach((l) => {
    const g = new THREE.Group();
    g.name = data.robot.links[l];
    scene.add(g);
    groupOfLink[l] = g;
    linkGroups.push(g);
  });
  const robotMeshes = [];
  const robotMaterial = new THREE.MeshLambertMaterial({ color: colours.robot });
  data.robot.shapes.forEach((shape, i) => {
    const m = new THREE.Mesh(geometry(shape), robotMaterial);
    setPose(m, shape.origin, 0);
    m.userData = { kind: "robot", link: data.robot.links[shape.link], shape: i };
    groupOfLink[shape.link].add(m);
    robotMeshes.push(m);
  });

  const objectMeshes = [];
  data.objects.forEach((o) => {
    const m = new THREE.Mesh(geometry(o),
      new THREE.MeshLambertMaterial({ color: colours[o.role] || 0x888888 }));
    m.name = o.name;
    m.userData = { kind: "object", moving: o.moving };
    setPose(m, o.pose, 0);
    scene.add(m);
    objectMeshes.push(m);
  });

  // the task targets, the grasp centre's path and where it is now
  data.targets.forEach((t) => {
    const m = new THREE.Mesh(new THREE.SphereBufferGeometry(t.name === "d" ? 0.012 : 0.008, 12, 8),
      new THREE.MeshBasicMaterial({ color: colours.goal, wireframe: t.name === "d" }));
    m.position.set(t.position[0], t.position[1], t.position[2]);
    m.userData = { kind: "target" };
    scene.add(m);
  });
  let handMarker = null;
  if (frames.length && frames[0].hand) {
    const points = frames.map((f) => new THREE.Vector3(f.hand[0], f.hand[1], f.hand[2]));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: colours.path }));
    line.userData = { kind: "path" };
    scene.add(line);
    handMarker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.006, 10, 8),
      new THREE.MeshBasicMaterial({ color: colours.path }));
    scene.add(handMarker);
  }
  // contacts: a red dot where a link touched an object, from the frame it happened on
  const contactDots = [];
  const nowMaterial = new THREE.MeshBasicMaterial({ color: colours.contact });
  const pastMaterial = new THREE.MeshBasicMaterial({ color: 0x8a5a5a });
  const dotGeometry = new THREE.SphereBufferGeometry(0.008, 8, 6);
  frames.forEach((f, k) => (f.contacts || []).forEach((c) => {
    const m = new THREE.Mesh(dotGeometry, nowMaterial);
    m.position.set(c[2], c[3], c[4]);
    m.userData = { kind: "contact", frame: k };
    scene.add(m);
    contactDots.push(m);
  }));

  // ---- posing a frame
  let current = 0;
  function pose(k) {
    current = Math.max(0, Math.min(last, k));
    const f = frames[current];
    linkGroups.forEach((g, i) => setPose(g, f.links, 7 * i));
    objectMeshes.forEach((m) => { if (m.userData.moving >= 0) setPose(m, f.objects, 7 * m.userData.moving); });
    if (handMarker) handMarker.position.set(f.hand[0], f.hand[1], f.hand[2]);
    contactDots.forEach((d) => {
      d.visible = d.userData.frame <= current;
      d.material = d.userData.frame === current ? nowMaterial : pastMaterial;
    });
    return f;
  }
  // the last frame whose time is not after t (the first frame before any)
  function frameAt(t) {
    let k = 0;
    while (k < last && frames[k + 1].t <= t) ++k;
    return k;
  }

  // ---- the renderer and a camera framing what is there at the start: robot and objects
  let renderer = null, error = "";
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(renderer.domElement);
  } catch (e) {
    renderer = null;
    error = "no WebGL: " + e.message;
  }
  pose(0);
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  robotMeshes.concat(objectMeshes).forEach((m) => box.expandByObject(m));
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(0.3, box.getSize(new THREE.Vector3()).length() / 2);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  camera.position.copy(centre).add(new THREE.Vector3(1.1, -1.6, 0.9).normalize().multiplyScalar(2.6 * radius));
  camera.lookAt(centre);
  function render() {
    if (renderer) renderer.render(scene, camera);
  }
  function resize() {
    const w = Math.max(1, container.clientWidth), h = Math.max(1, container.clientHeight);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h);
    render();
  }
  if (renderer) {
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.update();
    controls.addEventListener("change", render);
  }

  // ---- the self-check (#test): the world matrices (column-major) three.js has after posing
  // frame `start` and the last frame, and what the canvas shows: pixels that differ from the
  // background. It leaves frame `start` shown.
  function selfCheck(start) {
    const matrix = (o) => Array.from(o.matrixWorld.elements);
    pose(start);
    scene.updateMatrixWorld(true);
    const links = {};
    linkGroups.forEach((g) => { links[g.name] = matrix(g); });
    const meshes = robotMeshes.map((m) => ({ link: m.userData.link, matrix: matrix(m) }));
    pose(last);
    scene.updateMatrixWorld(true);
    const finals = {};
    objectMeshes.forEach((m) => { finals[m.name] = matrix(m); });
    pose(start);
    render();
    let drawn = 0;
    if (renderer) {
      const gl = renderer.getContext();
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const px = new Uint8Array(4 * w * h);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const bg = new THREE.Color(background);
      const r = Math.round(bg.r * 255), g = Math.round(bg.g * 255), b = Math.round(bg.b * 255);
      for (let i = 0; i < px.length; i += 4)
        if (Math.abs(px[i] - r) + Math.abs(px[i + 1] - g) + Math.abs(px[i + 2] - b) > 24) ++drawn;
    }
    const rect = renderer ? renderer.domElement.getBoundingClientRect() : null;
    return { webgl: renderer !== null, error: error, frames: frames.length, frame: current,
             row: frames[current].row, robot_meshes: robotMeshes.length,
             object_meshes: objectMeshes.length, contact_dots: contactDots.length, links: links,
             meshes: meshes, objects_final: finals, drawn_pixels: drawn,
             canvas: rect ? [rect.left, rect.top, rect.width, rect.height] : null };
  }

  // a page that shows another trial lets this one's WebGL context go (a browser keeps few)
  function dispose() {
    if (!renderer) return;
    renderer.dispose();
    renderer.forceContextLoss();
    renderer.domElement.remove();
    renderer = null;
  }

  return { frames: frames, last: last, colours: colours, background: background, error: error,
           webgl: renderer !== null, current: () => current, pose: pose, frameAt: frameAt,
           render: render, resize: resize, show: (k) => { const f = pose(k); render(); return f; },
           selfCheck: selfCheck, dispose: dispose };
}
