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
