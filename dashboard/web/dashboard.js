// The dashboard's page: one card per robot, kept up to date from /api/events. The score
// tables and the kitchen come drawn by the server (the same code as `saycan run --html`'s
// report), escaped there; every other text is set as text.
'use strict';

const cards = new Map();  // robot id -> its card's elements

function token() {
  return document.getElementById('token').value.trim();
}

// A token given in the address (#token=...) fills the field and leaves the address bar; the
// tab keeps it over a reload (sessionStorage), never beyond.
function takeToken() {
  const field = document.getElementById('token');
  const match = /(?:^#|&)token=([^&]+)/.exec(location.hash);
  if (match) {
    sessionStorage.setItem('token', decodeURIComponent(match[1]));
    history.replaceState(null, '', location.pathname);
  }
  field.value = sessionStorage.getItem('token') || '';
  field.addEventListener('change', () => sessionStorage.setItem('token', field.value.trim()));
}

async function post(path, body) {
  const response = await fetch(path, {
    method: 'POST',
    headers: {'Content-Type': 'application/json', 'Authorization': 'Bearer ' + token()},
    body: JSON.stringify(body),
  });
  const answer = await response.json().catch(() => ({error: 'HTTP ' + response.status}));
  if (!response.ok) throw new Error(answer.error || 'HTTP ' + response.status);
  return answer;
}

function say(output, text, error) {
  output.textContent = text;
  output.classList.toggle('error', Boolean(error));
}

function card(robotId) {
  let c = cards.get(robotId);
  if (c) return c;
  const node = document.getElementById('robot-template').content.firstElementChild.cloneNode(true);
  const q = (selector) => node.querySelector(selector);
  c = {
    node, name: q('.name'), state: q('.state'), form: q('.send'), text: q('.text'), answer: q('.answer'),
    instruction: q('.instruction'), steps: q('.steps'), table: q('.table'), kitchen: q('.kitchen'), requests: q('.requests'),
  };
  node.dataset.robot = robotId;
  node.setAttribute('aria-label', 'robot ' + robotId);
  c.name.textContent = robotId;
  c.text.setAttribute('aria-label', 'instruction for robot ' + robotId);
  c.form.addEventListener('submit', async (event) => {
    event.preventDefault();
    const text = c.text.value.trim();
    if (!text) return;
    try {
      const answer = await post('/api/robots/' + encodeURIComponent(robotId) + '/instructions', {text});
      say(c.answer, 'sent as request ' + answer.request_id);
      c.text.value = '';
    } catch (e) {
      say(c.answer, 'not sent: ' + e.message, true);
    }
  });
  const list = document.getElementById('robots');
  const after = [...list.children].find((other) => other.dataset.robot > robotId);
  list.insertBefore(node, after || null);
  document.getElementById('no-robots').hidden = true;
  cards.set(robotId, c);
  return c;
}

function cancelButton(c, request) {
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'cancel';
  button.textContent = 'Cancel';
  button.setAttribute('aria-label', 'cancel request "' + request.instruction + '"');
  button.addEventListener('click', async () => {
    try {
      await post('/api/requests/' + encodeURIComponent(request.request_id) + '/cancel', {});
      say(c.answer, 'cancel sent for request ' + request.request_id);
    } catch (e) {
      say(c.answer, 'not canceled: ' + e.message, true);
    }
  });
  return button;
}

function stepItem(step) {
  const li = document.createElement('li');
  li.textContent = step.skill + (step.ok ? ': ok' : ': failed: ' + step.reason);
  li.value = step.index;
  if (!step.ok) li.className = 'failed';
  return li;
}

function onRobot(robot) {
  const c = card(robot.robot_id);
  c.state.textContent = robot.state + (robot.queue > 0 ? ', ' + robot.queue + ' queued' : '');
  c.state.className = 'state ' + robot.state;
  const shown = robot.current || robot.requests.find((r) => r.steps.length > 0) || robot.requests[0];
  c.instruction.textContent = shown ? '“' + shown.instruction + '” — ' + shown.state : 'none yet';
  if (shown && shown.message) c.instruction.textContent += ': ' + shown.message;
  c.steps.replaceChildren(...(shown ? shown.steps.map(stepItem) : []));
  c.requests.replaceChildren(...robot.requests.map((r) => {
    const li = document.createElement('li');
    li.dataset.request = r.request_id;
    li.dataset.state = r.state;
    const label = document.createElement(r.report ? 'a' : 'span');
    label.textContent = '“' + r.instruction + '”';
    if (r.report) label.href = r.report;
    li.append(label, ' — ' + r.state + (r.message ? ': ' + r.message : ''));
    if (r.state === 'FAILED' || r.state === 'REJECTED') li.className = 'failed';
    if (!r.finished) li.append(cancelButton(c, r));
    return li;
  }));
}

function onTable(event) {
  const c = card(event.robot_id);
  c.table.innerHTML = event.html;
  c.table.dataset.request = event.request_id;
  // When each table was shown, for the benchmark that times publish to page.
  performance.mark('table ' + event.request_id + ' ' + event.table.step.index);
}

function onWorld(event) {
  card(event.robot_id).kitchen.innerHTML = event.svg;
}

function onGone(event) {
  const c = cards.get(event.robot_id);
  if (!c) return;
  c.node.remove();
  cards.delete(event.robot_id);
  document.getElementById('no-robots').hidden = cards.size > 0;
}

function connect() {
  const status = document.getElementById('connection');
  const events = new EventSource('/api/events');
  const handle = (name, f) => events.addEventListener(name, (e) => f(JSON.parse(e.data)));
  events.onopen = () => {
    status.textContent = 'live';
    // The stream starts with the whole state: what it no longer holds is gone.
    for (const id of [...cards.keys()]) onGone({robot_id: id});
  };
  events.onerror = () => { status.textContent = 'reconnecting…'; };
  handle('robot', onRobot);
  handle('table', onTable);
  handle('world', onWorld);
  handle('gone', onGone);
}

takeToken();
document.getElementById('token-form').addEventListener('submit', (event) => event.preventDefault());
connect();
