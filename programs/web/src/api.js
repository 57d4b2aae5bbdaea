// The HTTP client of the editor's server (docs/api.md). `fetch` and `EventSource` are
// injected so that tests can run it against fakes.

export class ApiError extends Error {
  constructor(status, body) {
    super((body && body.error) || `HTTP ${status}`);
    this.status = status;
    this.body = body || {};
  }
}

function libraryPath(name) {
  return '/api/library/' + encodeURIComponent(String(name).replace(/\.setplay$/, ''));
}

// A library name of a strategy file (docs/formations.md): NAME.strategy, DIR/NAME.strategy.json.
export const isStrategyName = (name) => typeof name === 'string' && name.endsWith('.strategy');

// A request that never reached the server (refused, reset, offline): not an HTTP error.
export class UnreachableError extends Error {
  constructor(cause) {
    super('the server is unreachable (' + (cause?.message || cause) + ')');
    this.unreachable = true;
  }
}

export function createApi({ fetch: fetchImpl = globalThis.fetch?.bind(globalThis), EventSource: ES = globalThis.EventSource, base = '' } = {}) {
  // Told of every request's fate: reachable(true) after an answer, (false) after a failure
  // to connect, so that the page can show that state and retry.
  const reachabilityListeners = new Set();
  const tell = (reachable) => { for (const fn of reachabilityListeners) fn(reachable); };
  async function send(url, init) {
    let res;
    try {
      res = await fetchImpl(url, init);
    } catch (e) {
      if (e?.name === 'AbortError') throw e;
      tell(false);
      throw new UnreachableError(e);
    }
    tell(true);
    return res;
  }

  async function request(method, path, { json, body, headers = {}, raw = false, signal } = {}) {
    const init = { method, headers: { ...headers }, signal };
    if (json !== undefined) {
      init.body = JSON.stringify(json);
      init.headers['Content-Type'] = 'application/json';
    } else if (body !== undefined) {
      init.body = body;
    }
    const res = await send(base + path, init);
    if (raw) return res;
    const text = await res.text();
    let data = null;
    if (text) {
      try { data = JSON.parse(text); } catch { data = { error: text }; }
    }
    if (!res.ok) throw new ApiError(res.status, data);
    return data;
  }

  return {
    onReachability: (fn) => { reachabilityListeners.add(fn); return () => reachabilityListeners.delete(fn); },
    // A cheap request to learn whether the server is back.
    ping: () => request('GET', '/api/profiles').then(() => true, (e) => { if (e instanceof UnreachableError) return false; return true; }),
    // `target` ("fcportugal") adds, as errors, what that program refuses to load.
    // `ball`: the scenario's ball {x, y}, for the geometry of `(pt ball)` (docs/api.md).
    parse: (text, profile, target, ball) => request('POST', '/api/parse', {
      json: { text, ...(profile ? { profile } : {}), ...(target && target !== 'none' ? { target } : {}), ...(ball ? { ball } : {}) },
    }),
    // The text the target loads, or ApiError 422 whose body.diagnostics say why not.
    exportText: (text, { target = 'fcportugal', profile } = {}) => request('POST', '/api/export', {
      json: { text, target, ...(profile ? { profile } : {}) },
    }),
    // The playbook figure of `setplay render` (all steps, or `step` alone) as SVG text.
    renderFigure: (text, { profile, setplay = 0, step, zoom = false } = {}) => request('POST', '/api/render', {
      json: { text, setplay, zoom, ...(profile ? { profile } : {}), ...(step != null ? { step } : {}) },
    }),
    validate: (text, profile) => request('POST', '/api/validate', { json: profile ? { text, profile } : { text } }),
    // One command of core's edit engine on `text`: {changed, patch, undo, document,
    // diagnostics, geometry}; with reply "patch" {changed, patch, undo, node: {path, value}, geometry}.
    edit: (text, command, profile, target, reply, ball) => request('POST', '/api/edit', {
      json: {
        text, command, ...(profile ? { profile } : {}), ...(target && target !== 'none' ? { target } : {}),
        ...(reply ? { reply } : {}), ...(ball ? { ball: { x: ball.x, y: ball.y } } : {}),
      },
    }),
    // One scenario-side command (moveBall, moveOpponent, addOpponent, removeOpponent) on
    // a scenario's JSON text (null: the one naming only `profile`): {changed, base, patch,
    // undo, text, scenario}.
    editScenario: (scenario, command, profile) => request('POST', '/api/scenario/edit', {
      json: { scenario, command, ...(profile ? { profile } : {}) },
    }),
    // One formation-editor command (setHome, setRegionCorner, setAttraction, movePriority)
    // on a strategy file's text: {changed, patch, undo, text}; the patch is written in C++.
    editStrategy: (text, command) => request('POST', '/api/strategy/edit', { json: { text, command } }),
    // libs/team/'s targets of every positioning for `ball` ([x, y]) and the coach's assignment:
    // {profile, formations, formation, positionings, targets, priority, robots}.
    strategyTargets: (text, ball, { formation, robots } = {}) => request('POST', '/api/strategy/targets', {
      json: { text, ball, ...(formation ? { formation } : {}), ...(robots ? { robots } : {}) },
    }),
    // The text of a new file, written by the printer.
    template: async (name) => (await request('POST', '/api/template', { json: { name } })).text,
    formatNode: async (node, kind) => (await request('POST', '/api/format', { json: { node, kind } })).text,
    formatText: async (text, strict = false) => (await request('POST', '/api/format', { json: { text, strict } })).text,
    profiles: () => request('GET', '/api/profiles'),

    listLibrary: async () => (await request('GET', '/api/library')).files || [],
    async readFile(name) {
      const res = await request('GET', libraryPath(name), { raw: true });
      const text = await res.text();
      if (!res.ok) {
        let data = null;
        try { data = JSON.parse(text); } catch { data = { error: text }; }
        throw new ApiError(res.status, data);
      }
      // X-Save-Refused: the file is larger than a save may send (docs/api.md).
      return { text, etag: res.headers.get('ETag'), saveRefused: res.headers.get('X-Save-Refused') };
    },
    // Saves only if the file still has `etag`; a 409 comes back as ApiError with body.etag.
    saveFile: (name, text, etag) => request('PUT', libraryPath(name), {
      json: { text }, headers: { 'If-Match': etag || '*' },
    }),
    createFile: (name, text) => request('POST', '/api/library', { json: { name, text } }),
    deleteFile: (name, etag) => request('DELETE', libraryPath(name), etag ? { headers: { 'If-Match': etag } } : {}),
    libraryEvents: () => new ES(base + '/api/library/events'),

    startPreview: (request_) => request('POST', '/api/preview', { json: request_ }),
    // The live preview of a preview request with a `session` (docs/api.md, POST /api/live).
    live: (request_, signal) => request('POST', '/api/live', { json: request_, signal }),
    previewEvents: (events, rate) => new ES(base + events + (rate != null ? `?rate=${rate}` : '')),

    // An evaluation (docs/api.md, "Evaluation"): {id, events}; its stream; cancelling it.
    startEval: (request_) => request('POST', '/api/eval', { json: request_ }),
    evalEvents: (events) => new ES(base + events),
    cancelEval: (id) => request('DELETE', '/api/eval/' + encodeURIComponent(id)),
  };
}

// Profiles as the views use them: a name -> profile map plus the shared vocabulary.
export function normalizeProfiles(raw) {
  const profiles = new Map();
  for (const p of (raw && raw.profiles) || []) profiles.set(p.name, p);
  return {
    defaultProfile: (raw && raw.defaultProfile) || 'rcss2d',
    nudge: (raw && raw.nudge) || {},  // the edit engine's arrow-key steps, metres by size
    profiles,
    playModes: (raw && raw.playModes) || [],
    // The trace's events, [{name, detail}]: detail is a robot's own hearing, belief or
    // re-send, which the timeline leaves out as the CLI's log does.
    traceEvents: (raw && raw.traceEvents) || [],
    actions: (raw && raw.actions) || [],
    conditions: (raw && raw.conditions) || [],
    conditionExtension: (raw && raw.conditionExtension) || null,
    compareSubjects: (raw && raw.compareSubjects) || [],
    compareOps: (raw && raw.compareOps) || [],
    passTypes: (raw && raw.passTypes) || [],
    paramTypes: (raw && raw.paramTypes) || [],
    // How the preview's robots judge the world: [{name, description}], the default first.
    semantics: (raw && raw.semantics) || [],
    // Who can run a preview: [{name: preview|rcssserver, available, why?}] (docs/api.md).
    engines: (raw && raw.engines) || [],
    // name -> { description, rules: Map code -> { construct, export, exportRewrites, severity, withoutTarget, name } }
    targets: new Map(((raw && raw.targets) || []).map((t) => [t.name, {
      description: t.description, rules: new Map((t.rules || []).map((r) => [r.code, r])),
    }])),
  };
}
