// Getting a play out of the page: the text as a .setplay file or on the clipboard, and
// the playbook figure (the one `setplay render` draws) as SVG or PNG.
import { downloadText, downloadBlob } from './dom.js';
import { isStrategyName } from './api.js';

const baseName = (st) => st.file.name || st.model?.setplays?.[st.selection.setplay]?.name || 'setplay';

// A strategy file downloads as itself, NAME.strategy.json (issue 26, F7).
export function textFileName(st) {
  return isStrategyName(st.file.name) ? st.file.name + '.json' : baseName(st) + '.setplay';
}

export function downloadSetplayText(st) {
  const name = textFileName(st);
  downloadText(name, st.text, isStrategyName(st.file.name) ? 'application/json;charset=utf-8' : 'text/plain;charset=utf-8');
  return name;
}

export async function copySetplayText(st, clipboard = navigator.clipboard) {
  await clipboard.writeText(st.text);
  return st.text.length;
}

async function figureSvg(ctx) {
  const st = ctx.getState();
  const { svg } = await ctx.api.renderFigure(st.text, { profile: st.profileName, setplay: st.selection.setplay || 0 });
  return { st, svg };
}

export async function downloadFigureSvg(ctx) {
  const { st, svg } = await figureSvg(ctx);
  const name = baseName(st) + '.svg';
  downloadText(name, svg, 'image/svg+xml');
  return name;
}

// The SVG drawn on a canvas at `scale` × its own size, then encoded as PNG.
export async function downloadFigurePng(ctx, scale = 2) {
  const { st, svg } = await figureSvg(ctx);
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  try {
    const image = new Image();
    await new Promise((resolve, reject) => {
      image.onload = resolve;
      image.onerror = () => reject(new Error('the figure could not be drawn'));
      image.src = url;
    });
    const canvas = document.createElement('canvas');
    canvas.width = Math.ceil(image.naturalWidth * scale);
    canvas.height = Math.ceil(image.naturalHeight * scale);
    canvas.getContext('2d').drawImage(image, 0, 0, canvas.width, canvas.height);
    const blob = await new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
    if (!blob) throw new Error('the figure could not be encoded as PNG');
    const name = baseName(st) + '.png';
    downloadBlob(name, blob);
    return name;
  } finally {
    URL.revokeObjectURL(url);
  }
}
