// npm start: install what is missing, then serve the studio with Vite (it prints the URL).
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { ensureDependencies } from './install.mjs';

const root = new URL('..', import.meta.url).pathname;
ensureDependencies();
const vite = spawn(join(root, 'node_modules', '.bin', 'vite'), process.argv.slice(2), { cwd: root, stdio: 'inherit' });
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => vite.kill(signal));
vite.on('exit', (code) => process.exit(code ?? 0));
