import { defineConfig } from "vite";

// The build goes where the Python package serves it from (git-ignored).
export default defineConfig({
  base: "/",
  build: {
    outDir: "../python/impulso/server/static",
    emptyOutDir: true,
    chunkSizeWarningLimit: 4000,
    sourcemap: false,
  },
  server: {
    proxy: { "/api": "http://127.0.0.1:8000" },
  },
});
