// Test helpers: a tiny hand-built model with real byte spans.
import { byteLength } from '../../src/utf8.js';

export function spanOf(text, needle, from = 0) {
  const i = text.indexOf(needle, from);
  if (i < 0) throw new Error('not in text: ' + needle);
  const begin = byteLength(text.slice(0, i));
  return [begin, begin + byteLength(needle)];
}

// "; commentaire élève ☺\n" before the setplay makes byte and string offsets differ.
export function smallDocument() {
  const text = '; commentaire élève ☺ 😀\n(setplay :name c :players (list (playerRole :roleName r) (playerRole :roleName s))\n'
    + '  :steps (seq\n'
    + '    (step :id 0 :waitTime 1 :abortTime 2\n'
    + '      :participants (list (at r (pt :x 1 :y 2)) (at s (pt :x 3 :y -4)))\n'
    + '      :leadPlayer r\n'
    + '      :transitions (list (nextStep :id 1)))\n'
    + '    (step :id 1 :waitTime 0 :abortTime 0 ; über\n'
    + '      :participants (list (at r (pt :x 5 :y 6)) s) :leadPlayer s)))\n';
  const step0 = text.indexOf('(step :id 0');
  const step1 = text.indexOf('(step :id 1');
  const pt = (needle, from, x, y) => ({ point: 'xy', x, y, span: spanOf(text, needle, from) });
  const region = (needle, from, x, y) => ({ region: 'point', point: pt(needle, from, x, y), span: spanOf(text, needle, from) });
  const step0End = text.indexOf('(nextStep :id 1)))') + '(nextStep :id 1)))'.length;
  const step1End = text.indexOf(':leadPlayer s)') + ':leadPlayer s)'.length;
  const model = {
    setplays: [{
      name: 'c', invertible: false, parameters: [],
      players: [{ role: 'r', span: spanOf(text, '(playerRole :roleName r)') }, { role: 's', span: spanOf(text, '(playerRole :roleName s)') }],
      steps: [
        {
          id: 0, waitTime: 1, abortTime: 2,
          participants: [
            { player: { role: 'r', span: spanOf(text, 'r', text.indexOf('(at r', step0) + 4) }, at: region('(pt :x 1 :y 2)', step0, 1, 2), span: spanOf(text, '(at r (pt :x 1 :y 2))', step0) },
            { player: { role: 's', span: spanOf(text, 's', text.indexOf('(at s', step0) + 4) }, at: region('(pt :x 3 :y -4)', step0, 3, -4), span: spanOf(text, '(at s (pt :x 3 :y -4))', step0) },
          ],
          leadPlayer: { role: 'r', span: spanOf(text, 'r', text.indexOf(':leadPlayer r') + 12) },
          transitions: [{ kind: 'nextStep', nextStep: 1, directives: [], comments: [], span: spanOf(text, '(nextStep :id 1)') }],
          comments: [],
          span: [byteLength(text.slice(0, step0)), byteLength(text.slice(0, step0End))],
        },
        {
          id: 1, waitTime: 0, abortTime: 0,
          participants: [
            { player: { role: 'r', span: spanOf(text, 'r', text.indexOf('(at r', step1) + 4) }, at: region('(pt :x 5 :y 6)', step1, 5, 6), span: spanOf(text, '(at r (pt :x 5 :y 6))', step1) },
            { player: { role: 's', span: spanOf(text, 's', text.indexOf(' s)', step1) + 1) }, span: spanOf(text, 's', text.indexOf(' s)', step1) + 1) },
          ],
          leadPlayer: { role: 's', span: spanOf(text, 's', text.indexOf(':leadPlayer s') + 12) },
          transitions: [], comments: [],
          span: [byteLength(text.slice(0, step1)), byteLength(text.slice(0, step1End))],
        },
      ],
      comments: [], trailingComments: [],
      span: [byteLength(text.slice(0, text.indexOf('(setplay'))), byteLength(text.trimEnd())],
    }],
    trailingComments: [],
  };
  return { text, model };
}

// A stand-in for POST /api/scenario/edit that answers as the engine does: `base` (the text
// edited, `{"profile": P}` for none), the patch and its inverse in UTF-8 bytes of the
// common prefix and suffix, the new `text` and its decoded `scenario`. `gate`, when given,
// is awaited before each answer (an engine that is slow to answer).
export function fakeScenarioEngine({ gate = null } = {}) {
  const log = [];
  const engine = {
    log,
    async editScenario(scenario, command, profile) {
      log.push({ scenario, command, profile });
      if (gate) await gate();
      const base = scenario ?? `{"profile": "${profile || 'rcss2d'}"}\n`;
      const own = JSON.parse(base);
      const opponents = own.opponents || [];
      if (command.type === 'moveBall') own.ball = { x: command.x, y: command.y };
      else if (command.type === 'addOpponent') own.opponents = [...opponents, { number: opponents.length + 1, x: command.x, y: command.y }];
      else if (command.type === 'moveOpponent' || command.type === 'removeOpponent') {
        if (!opponents[command.index]) throw new Error(`no opponent ${command.index}`);
        own.opponents = command.type === 'removeOpponent' ? opponents.filter((_, i) => i !== command.index)
          : opponents.map((o, i) => (i === command.index ? { ...o, x: command.x, y: command.y } : o));
      }
      const text = JSON.stringify(own, null, 2) + '\n';
      let start = 0;
      while (start < base.length && start < text.length && base[start] === text[start]) start++;
      let endBase = base.length, endText = text.length;
      while (endBase > start && endText > start && base[endBase - 1] === text[endText - 1]) { endBase--; endText--; }
      const from = byteLength(base.slice(0, start));
      const patch = { from, to: from + byteLength(base.slice(start, endBase)), text: text.slice(start, endText) };
      const undo = { from, to: from + byteLength(patch.text), text: base.slice(start, endBase) };
      return {
        changed: base !== text, base, patch, undo, text,
        scenario: { profile: own.profile, ball: own.ball || { x: 0, y: 0 }, opponents: (own.opponents || []).map((o) => ({ ...o, behaviour: 'mark_nearest' })) },
      };
    },
  };
  return engine;
}
