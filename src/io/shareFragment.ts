/** The key of a share link's fragment: `#s=<version>.<data>`. */
export const LINK_KEY = 's';

/**
 * Whether a URL fragment (with or without '#') is a share link's. Cheap and
 * separate from the codec, so the studio can tell at start whether to load
 * the codec at all.
 */
export function isShareFragment(fragment: string): boolean {
  return fragment.replace(/^#/, '').startsWith(`${LINK_KEY}=`);
}
