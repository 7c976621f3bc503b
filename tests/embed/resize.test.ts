import { describe, expect, it } from 'vitest';
import { shouldPostHeight } from '../../src/embed/messages.ts';

describe('shouldPostHeight (embed.html, issue 15 defect 4)', () => {
  it('posts the first height, every growth and a shrink of more than 1 px', () => {
    expect(shouldPostHeight(689, -1)).toBe(true);
    expect(shouldPostHeight(690, 689)).toBe(true);
    expect(shouldPostHeight(700, 689)).toBe(true);
    expect(shouldPostHeight(687, 689)).toBe(true);
  });
  it('ignores a repeated height and a 1 px shrink', () => {
    expect(shouldPostHeight(689, 689)).toBe(false);
    expect(shouldPostHeight(689, 690)).toBe(false);
  });
  it('an alternating 689/690 posts twice, then never again', () => {
    let last = -1;
    let posts = 0;
    for (let i = 0; i < 100; i++) {
      const h = i % 2 === 0 ? 689 : 690;
      if (shouldPostHeight(h, last)) {
        last = h;
        posts++;
      }
    }
    expect(posts).toBe(2);
    expect(last).toBe(690);
  });
});
