// A run's time series from the server's Arrow IPC stream (`format=arrow`): float64 columns in
// record batches, read by apache-arrow, into the page's Series (NaN, a value the run did not
// have, becomes null as it is in the JSON form).

import { tableFromIPC } from "apache-arrow";
import type { Series } from "../model/timeseries";

export function seriesFromArrow(bytes: Uint8Array | ArrayBuffer): Series {
  const table = tableFromIPC(bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes));
  const columns = table.schema.fields.map((f) => f.name);
  const data: Series["data"] = {};
  const rows = table.numRows;
  for (const name of columns) {
    const vector = table.getChild(name);
    const out: (number | null)[] = new Array(rows);
    if (vector) {
      let i = 0;
      for (const chunk of vector.data) {
        const values = chunk.values as Float64Array;
        for (let k = 0; k < chunk.length; k++, i++) {
          const v = values[chunk.offset + k];
          out[i] = Number.isNaN(v) ? null : v;
        }
      }
    }
    data[name] = out;
  }
  return { columns, rows, data };
}
