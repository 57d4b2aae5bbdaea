// Syntax highlighting of the setplay s-expression language for CodeMirror 6, as a
// stream tokenizer: `;` comments, `:keywords`, heads after `(`, numbers, names.
import { StreamLanguage, HighlightStyle, syntaxHighlighting } from '@codemirror/language';
import { tags } from '@lezer/highlight';

const setplayTokens = {
  name: 'setplay',
  startState: () => ({ afterParen: false }),
  token(stream, state) {
    if (stream.eatSpace()) return null;
    const ch = stream.peek();
    if (ch === ';') { stream.skipToEnd(); return 'comment'; }
    if (ch === '(' || ch === ')') {
      stream.next();
      state.afterParen = ch === '(';
      return 'paren';
    }
    const wasHead = state.afterParen;
    state.afterParen = false;
    if (ch === ':') { stream.next(); stream.eatWhile(/[A-Za-z0-9_-]/); return 'atom'; }
    if (stream.match(/^-?(\d+\.?\d*|\.\d+)(?![A-Za-z_])/)) return 'number';
    if (stream.match(/^(<=|>=|==|!=|<|>|\+|-|\*|\/)(?=[\s()])/)) return 'operator';
    if (stream.eatWhile(/[A-Za-z0-9_-]/)) {
      const word = stream.current();
      if (wasHead) return word === 'setplay' || word === 'step' ? 'keyword' : 'def';
      if (word === 'true' || word === 'false' || word === 'our' || word === 'opp') return 'bool';
      return 'variableName';
    }
    stream.next();
    return 'invalid';
  },
  languageData: { commentTokens: { line: ';' } },
};

export const setplayLanguage = StreamLanguage.define(setplayTokens);

export const setplayHighlight = syntaxHighlighting(HighlightStyle.define([
  { tag: tags.comment, color: '#7f8b99', fontStyle: 'italic' },
  { tag: tags.keyword, color: '#c792ea', fontWeight: '600' },
  { tag: tags.definition(tags.variableName), color: '#82aaff' },
  { tag: tags.atom, color: '#f0b76a' },
  { tag: tags.number, color: '#9ad67e' },
  { tag: tags.bool, color: '#ff9e8a' },
  { tag: tags.operator, color: '#89ddff' },
  { tag: tags.paren, color: '#6c7a89' },
  { tag: tags.variableName, color: '#e2e8f0' },
  { tag: tags.invalid, color: '#ff6b6b' },
]));
