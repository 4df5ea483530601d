// The command line the JavaScript clients share: files, and `--frames 0,5,12`
// (the frames to report; frame 0 alone without it).
export function parseArgs(argv) {
  const files = [];
  let frames = [0];
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--frames') frames = argv[++i].split(',').map(Number);
    else files.push(argv[i]);
  }
  return { files, frames };
}
