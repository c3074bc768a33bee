// The Spanish of the scenario's other rules (issue 17, item 2): each code the server gives
// (docs/web.md, "Message codes") worded from its params and the form's labels. English keeps the
// server's own sentence (`msg`, the command line's), which names the scenario's fields as the
// YAML does; these codes have no English template of their own.

import type { Lang } from "./index";
import { localeOf } from "../model/format";

type Params = Record<string, unknown>;
/** `name(path)`: the form's label of a field beside this one, or the path */
type Words = (p: Params, name: (path: string) => string, n: (x: unknown) => string) => string;

const ES: Record<string, Words> = {
  invalid: () => "no es válido",
  not_a_boolean: () => "debe ser verdadero o falso",
  not_a_date: () => "debe ser una fecha y hora ISO 8601 (2026-01-01T00:00:00Z)",
  not_a_string: () => "debe ser un texto",
  not_a_list: () => "debe ser una lista",
  not_a_mapping: () => "debe ser un conjunto de campos (clave: valor)",
  vector3: () => "debe ser una lista de 3 números [x, y, z]",
  too_few_items: (p, _, n) => `debe tener al menos ${n(p.min)} elementos`,
  too_many_items: (p, _, n) => `debe tener como máximo ${n(p.max)} elementos`,
  text_too_long: (p, _, n) => `debe tener como máximo ${n(p.max)} caracteres`,
  one_of: (p) => `debe ser uno de ${String(p.expected ?? "")}`,
  bad_quantity: () => "no es una cantidad válida para este campo (revise la unidad)",
  // the spacecraft and its thrusters
  inertia_shape: () => "debe ser una matriz 3×3, o la diagonal [Ixx, Iyy, Izz]",
  inertia_too_large: (p, _, n) => `las componentes deben ser como máximo ${n(p.limit)} kg·m²: revise las unidades`,
  inertia_too_small: (p, _, n) => `el menor momento principal está por debajo de ${n(p.limit)} kg·m²: revise las unidades`,
  inertia_not_symmetric: () => "debe ser simétrica y no nula",
  inertia_not_positive: () => "debe ser definida positiva (todos los momentos principales mayores que 0)",
  inertia_triangle: () => "los momentos principales deben cumplir la desigualdad triangular (I1 + I2 ≥ I3): ningún sólido rígido los tiene",
  inertia_ill_conditioned: () => "la inercia está mal condicionada: ningún sólido rígido es tan delgado",
  box_inertia: () => "las aristas y la masa dan una inercia de caja imposible",
  zero_vector: () => "no debe ser el vector nulo",
  component_too_large: (p, _, n) => `cada componente debe ser como máximo ${n(p.limit)} en valor absoluto`,
  fractions_sum: () => "la fracción especular más la difusa debe ser como máximo 1",
  layout_or_custom: () => "indique una disposición (con su empuje e Isp) o una lista propia de propulsores, no ambas",
  duplicate_id: (p) => `el número ${String(p.id)} está repetido`,
  no_such_thruster: (p) => `el propulsor ${String(p.thruster)} no existe en esta disposición`,
  thruster_twice: (p) => `el propulsor ${String(p.thruster)} aparece dos veces`,
  listed_twice: () => "no debe nombrar dos veces el mismo cuerpo",
  // the firings
  firing_after_end: (p, name, n) =>
    `empieza al final de la simulación o después (${name("duration_s")}: ${n(p.duration_s)} s); un encendido debe empezar al menos ${n(p.min_s)} s antes`,
  propellant: (p, _, n) =>
    `quemaría ${n(p.propellant_kg)} kg de combustible y dejaría menos de ${n(p.min_kg)} kg de masa: acorte los encendidos o suba el Isp`,
  longer_than_period: (p, _, n) => `es más largo que el periodo de control (${n(p.period_s)} s)`,
  // the orbit
  one_orbit: () => "indique exactamente una forma de órbita: circular, kepleriana, vector de estado o TLE",
  epoch_range: () => "la época está fuera de los años que impulso admite",
  periapsis_below_surface: () => "el periapsis queda por debajo de la superficie de la Tierra",
  beyond_hill_sphere: () => "queda más allá de la esfera de Hill de la Tierra, donde manda el Sol",
  below_surface: () => "queda por debajo de la superficie de la Tierra",
  too_fast: () => "la velocidad es demasiadas veces la de escape a ese radio",
  velocity_parallel: () => "no debe ser nula ni paralela a la posición (no hay plano de la órbita)",
  tle_invalid: () => "el TLE no es válido",
  tle_lines: () => "debe ser las dos líneas de un TLE",
  tle_length: (p, _, n) => `debe tener ${n(p.length)} caracteres`,
  tle_line_number: (p) => `debe empezar por el número de línea ${String(p.number)} y un espacio`,
  tle_checksum: () => "la suma de control no cuadra: la línea está dañada",
  tle_satellites: () => "las dos líneas son de satélites distintos",
  tle_range: () => "un valor del TLE está fuera de su rango",
  sgp4_failed: () => "SGP4 no puede propagar este TLE hasta la época de la órbita",
  tle_age: () => "la época está lejos de la del TLE: el error de SGP4 crece kilómetros por día",
  // the models
  zonal_degree: () => "debe ser un entero de 2 a 6",
  gravity_choice: () => "debe ser masa puntual, zonales J2…J6 o el campo EGM2008 con su grado y orden",
  order_above_degree: (p, _, n) => `debe ser como máximo el grado (${n(p.degree)})`,
  shape_choice: () => "debe ser las caras del cuerpo o una esfera (cannonball) con su área",
  rk4_needs_step: () => "rk4 necesita su paso fijo",
  needs_nonlinear: () => "necesita el modelo de actitud acoplado (no lineal)",
  env_needs_attitude_model: () => "el entorno real necesita el modelo de actitud acoplado, o ninguno",
  facets_need_attitude: () => "las caras necesitan la actitud: sin modelo de actitud, use una esfera (cannonball)",
  panels_need_drag_or_srp: () => "los paneles solo actúan con la resistencia o la presión de radiación: active una",
  eop_span: () => "el fichero de orientación de la Tierra no cubre las fechas de la simulación",
  eop_predictions: () => "la simulación llega a las predicciones del fichero: UT1 − UTC y el polo son ahí previsiones",
  space_weather_file: () => "el fichero de clima espacial no sirve para las fechas de la simulación",
  file_unreadable: () => "no se puede leer el fichero",
  // control
  control_needs_attitude: () => "necesita la actitud: sin modelo de actitud solo se propaga la órbita",
  control_too_fast: () => "es demasiado rápido para la frecuencia de control: baje el ancho de banda o suba la frecuencia",
  too_many_segments: () => "da demasiados tramos (tiempo × frecuencia × propulsores): acorte la simulación o baje la frecuencia",
  not_controllable: (p) => `no puede dar par alrededor del eje ${String(p.axes ?? "")} del cuerpo: el control necesita par en ambos sentidos en cada eje`,
  gains_both: () => "las ganancias explícitas necesitan kp y kd",
  gains_either: () => "indique el ancho de banda y el amortiguamiento, o las ganancias, no ambos",
  below_field: (p, name) => `debe ser menor que «${name(String(p.other))}»`,
  mpc_modulation: () => "el control MPC planifica pulsos para el modulador del resto: PWPF dispararía otros",
  no_modes: () => "debe tener al menos un modo",
  mode_order: () => "no debe empezar antes que el modo anterior",
  // files and campaigns
  not_a_scenario: () => "no es un escenario",
  not_yaml: () => "no es YAML válido",
  not_json: () => "no es JSON válido",
  empty_file: () => "el fichero está vacío",
  no_such_file: () => "no existe el fichero",
  is_a_directory: () => "es una carpeta, no un fichero",
  ascending: () => "deben ir en orden creciente, cada instante una vez",
  path_not_text: () => "una ruta debe ser un texto como spacecraft.mass_kg",
  grid_values: (p, _, n) => `debe tener de 1 a ${n(p.max)} valores`,
};

export const SPANISH_CODES = Object.keys(ES);

/** the Spanish of an issue whose code is one of these; null otherwise (or in English) */
export function ruleText(code: string | undefined, params: Params, name: (path: string) => string, lang: Lang): string | null {
  const words = lang === "es" && code ? ES[code] : undefined;
  if (!words) return null;
  const n = (x: unknown) => new Intl.NumberFormat(localeOf(lang), { maximumSignificantDigits: 6 }).format(typeof x === "number" ? x : Number(x));
  return words(params, name, n);
}
