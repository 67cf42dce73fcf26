// Glue only: load the wasm module, wire the controls, show what Rust computed.
import init, { version, minFilmThickness } from './pkg/rotorlab.js';

const $ = (id) => document.getElementById(id);

function showError(message) {
  const banner = $('banner');
  banner.textContent = message;
  banner.hidden = false;
}

function update() {
  const eps = Number($('eps').value);
  const ki = Number($('ki').value);
  const dalpha = Number($('dalpha').value);
  $('eps-out').textContent = eps.toFixed(2);
  $('ki-out').textContent = ki.toFixed(2);
  $('dalpha-out').textContent = dalpha.toFixed(0);
  const h = minFilmThickness(eps, 0, ki, dalpha, 720);
  $('hmin').textContent = h > 0 ? h.toFixed(4) : `${h.toFixed(4)} (film contact)`;
}

try {
  await init();
  $('version').textContent = version();
  for (const id of ['eps', 'ki', 'dalpha']) $(id).addEventListener('input', update);
  update();
} catch (err) {
  showError(`The simulator could not start: ${err}`);
  throw err;
}
