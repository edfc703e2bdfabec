// The replay's ground: a plane textured with a grid of 1 m lines and fainter 0.1 m lines, so that
// scale and motion show. Not THREE.GridHelper: its lines are GL lines, and SwiftShader (Chromium's
// WebGL without a GPU, headless too) drops a line with an end behind the camera instead of
// clipping it, so of a 40 m grid around the robot only a far corner was drawn. A plane is
// triangles, which every renderer clips, and its mipmaps fade the 0.1 m lines with distance
// where lines would alias.
import * as THREE from 'three';

const pixelsPerMetre = 512;
const colours = { ground: '#ffffff', tenth: '#d9d9d9', metre: '#8c8c8c' };

/// One square metre of the grid; the metre line lies on the tile's edges, half on each side.
function tile() {
  const n = pixelsPerMetre;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = n;
  const g = canvas.getContext('2d');
  g.fillStyle = colours.ground;
  g.fillRect(0, 0, n, n);
  const line = (colour, at, width) => {
    g.fillStyle = colour;
    g.fillRect(at - width / 2, 0, width, n);
    g.fillRect(0, at - width / 2, n, width);
  };
  for (let i = 1; i < 10; ++i) line(colours.tenth, (i * n) / 10, 2);
  line(colours.metre, 0, 4);
  line(colours.metre, n, 4);
  return canvas;
}

/// A ground of `metres` x `metres` in the x-y plane (z up) centred on the origin; an even
/// `metres` puts the metre lines on whole metres.
export function groundGrid(renderer, metres) {
  const map = new THREE.CanvasTexture(tile());
  map.wrapS = map.wrapT = THREE.RepeatWrapping;
  map.repeat.set(metres, metres);
  map.anisotropy = renderer.capabilities.getMaxAnisotropy();
  map.colorSpace = THREE.SRGBColorSpace;
  return new THREE.Mesh(new THREE.PlaneGeometry(metres, metres),
                        new THREE.MeshStandardMaterial({ map: map, roughness: 1 }));
}
