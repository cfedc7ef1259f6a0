import { defineConfig } from "vite";

// Relative asset paths, so the app works under any prefix the aerie binary serves it from.
export default defineConfig({
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 1024 },
});
