import { run } from '../../src/cli/main.ts';

/** Runs the CLI in-process and collects what it printed and its exit status. */
export function cli(...argv: string[]): { status: number; stdout: string; stderr: string } {
  let stdout = '';
  let stderr = '';
  const status = run(
    argv,
    (s) => {
      stdout += s;
    },
    (s) => {
      stderr += s;
    },
  );
  return { status, stdout, stderr };
}
