// Bundles the editor into OUT (the build tree's share/setplay/web, which `setplay serve`
// serves): app.js (our modules + CodeMirror, minified), index.html, style.css.
// Beside each, a brotli and a gzip copy (`app.js.br`, `app.js.gz` …), compressed once here.
//   node programs/web/build.mjs OUT [DEPFILE]
// DEPFILE (Make syntax) lists every module the bundle read, so that the build reruns
// the bundler when one changes without a list of sources to keep.
import { build } from 'esbuild';
import { mkdirSync, copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync, brotliCompressSync, constants } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.argv[2] || 'dist');
const depfile = process.argv[3];
mkdirSync(out, { recursive: true });
const result = await build({
  metafile: Boolean(depfile),
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'esm',
  minify: process.env.SETPLAY_WEB_MINIFY !== '0',
  target: ['chrome110', 'firefox115', 'safari16'],
  outfile: join(out, 'app.js'),
  legalComments: 'none',
  logLevel: 'warning',
});
const statics = ['index.html', 'style.css'].map((f) => join(here, 'static', f));
for (const f of statics) copyFileSync(f, join(out, f.slice(f.lastIndexOf('/') + 1)));
if (depfile) {
  const inputs = Object.keys(result.metafile.inputs).map((f) => resolve(f)).concat(statics);
  const escape = (f) => f.replace(/ /g, '\\ ');
  writeFileSync(depfile, `${escape(join(out, 'app.js'))}: ${inputs.map(escape).join(' \\\n  ')}\n`);
}
// Compressed once, here: the server sends a copy to a browser that accepts its coding.
for (const f of ['app.js', 'index.html', 'style.css']) {
  const file = join(out, f);
  const bytes = readFileSync(file);
  writeFileSync(file + '.br', brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY } }));
  writeFileSync(file + '.gz', gzipSync(bytes, { level: constants.Z_BEST_COMPRESSION }));
}
console.log('web bundle written to ' + out);
