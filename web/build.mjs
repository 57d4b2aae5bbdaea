// Bundles the editor into dist/ (the folder `setplay serve` serves when it has an
// index.html): app.js (our modules + CodeMirror, minified), index.html, style.css, and a
// brotli and a gzip copy of each (`app.js.br`, `app.js.gz`…).
import { build } from 'esbuild';
import { mkdirSync, copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync, brotliCompressSync, constants } from 'node:zlib';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || join(here, 'dist');
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'esm',
  minify: process.env.SETPLAY_WEB_MINIFY !== '0',
  target: ['chrome110', 'firefox115', 'safari16'],
  outfile: join(out, 'app.js'),
  legalComments: 'none',
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) copyFileSync(join(here, 'static', f), join(out, f));
// Compressed once, here: the server sends a copy to a browser that accepts its coding.
for (const f of ['app.js', 'index.html', 'style.css']) {
  const file = join(out, f);
  const bytes = readFileSync(file);
  writeFileSync(file + '.br', brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY } }));
  writeFileSync(file + '.gz', gzipSync(bytes, { level: constants.Z_BEST_COMPRESSION }));
}
console.log('web bundle written to ' + out);
