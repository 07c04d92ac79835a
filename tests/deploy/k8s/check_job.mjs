// Validates a Kubernetes Job manifest offline against the Kubernetes API's own OpenAPI schema,
// as compiled by kubernetes-models (batch/v1 Job: types, enums, required fields, quantity
// formats; it does not reject unknown fields). Parses the file with the `yaml` package.
// Prints "valid: <kind> <name>" and exits 0, or prints one line per schema error, naming the
// field as a path (`spec.completions: must be integer`), and exits 1.
//   node check_job.mjs <npm prefix with node_modules> <manifest.yaml>
import { readFile } from "node:fs/promises";
import { pathToFileURL } from "node:url";

const [prefix, file] = process.argv.slice(2);
if (!prefix || !file) {
  console.error("usage: node check_job.mjs <npm prefix> <manifest.yaml>");
  process.exit(2);
}
// kubernetes-models ships an ES module beside its CommonJS build (index.mjs): loaded by file from the prefix's
// node_modules (its own imports then resolve there too).
const module_url = (path) => pathToFileURL(`${prefix.replace(/\/?$/, "/")}node_modules/${path}`).href;
const { Job } = await import(module_url("kubernetes-models/batch/v1/index.mjs"));
const YAML = await import(module_url("yaml/dist/index.js"));

const fail = (lines) => {
  for (const line of lines) console.error(`check_job: ${file}: ${line}`);
  process.exit(1);
};

const documents = YAML.parseAllDocuments(await readFile(file, "utf8"));
if (documents.length !== 1) fail([`expected one YAML document, found ${documents.length}`]);
const [document] = documents;
if (document.errors.length) fail(document.errors.map((e) => `YAML: ${e.message}`));
const manifest = document.toJS();
if (manifest?.apiVersion !== "batch/v1" || manifest?.kind !== "Job")
  fail([`expected apiVersion batch/v1, kind Job; found ${manifest?.apiVersion} ${manifest?.kind}`]);

try {
  new Job(manifest).validate();
} catch (error) {
  if (!Array.isArray(error.errors)) throw error;
  // "/spec/template/spec/containers/0/name" -> "spec.template.spec.containers[0].name"
  const field = (pointer) =>
    pointer
      .split("/")
      .slice(1)
      .map((part) => part.replace(/~1/g, "/").replace(/~0/g, "~"))
      .reduce((path, part) => (/^\d+$/.test(part) ? `${path}[${part}]` : path ? `${path}.${part}` : part), "");
  fail(
    error.errors.map((e) => {
      if (e.keyword === "required")
        return `${[field(e.instancePath), e.params.missingProperty].filter(Boolean).join(".")}: is required`;
      return `${field(e.instancePath) || "(document)"}: ${e.message}`;
    }),
  );
}
console.log(`valid: ${manifest.kind} ${manifest.metadata?.name}`);
