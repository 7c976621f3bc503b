import { formatLink } from '../formats/link.ts';
import type { Messages } from '../i18n/index.ts';
import type { Controller } from '../model/controller.ts';
import { MAX_LINK } from '../model/limits.ts';
import { linkUrl } from './address.ts';

/** Copies the state's link to the clipboard, or says the link to copy, or why there is none. */
export async function copyLink(
  win: Window,
  controller: Controller,
  S: Messages['app'],
): Promise<void> {
  const url = linkUrl(win, formatLink(controller.state));
  if ('tooLong' in url) {
    controller.notify('status', S.linkTooLong(url.tooLong, MAX_LINK));
    return;
  }
  try {
    await win.navigator.clipboard.writeText(url.href);
    controller.notify('status', S.copied);
  } catch {
    controller.notify('status', S.copyThis(url.href));
  }
}
