// The linter of weft.js, its three.js adapter, the demo and the browser tests (`npx eslint`
// in web/, run by the test command): ESLint's recommended rules, so an identifier a module
// uses but does not import (no-undef) or imports and never uses (no-unused-vars) fails.
import js from '@eslint/js';
import globals from 'globals';

export default [
  { ignores: ['node_modules/**'] },
  js.configs.recommended,
  {
    files: ['**/*.js', '**/*.mjs'],
    languageOptions: {
      ecmaVersion: 2024,
      sourceType: 'module',
      globals: { ...globals.browser, GPUBufferUsage: 'readonly', GPUTextureUsage: 'readonly', GPUShaderStage: 'readonly', GPUMapMode: 'readonly' },
    },
  },
  {
    files: ['test/run.mjs', 'test/validate_gltf.mjs', 'serve.mjs'],
    languageOptions: { globals: { ...globals.node } },
  },
];
