id: syn-4205
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_A, length: 0.16956380775779759, volume: 0.09203493677486639,
  height: 0.7252695733708392}
- {id: 1, label: HEAD, length: 0.08118623095556728, volume: 0.11171946291226699, height: 0.8979895755770662}
- {id: 2, label: BODY, length: 0.11878976092029567, volume: 0.3369834441402686, height: 0.6330948449825721}
- {id: 3, label: LEG_A, length: 0.22276794684594967, volume: 0.17716073523660542,
  height: 0.24029535864978907}
- {id: 4, label: ARM_B, length: 0.19023678451474726, volume: 0.0965975752835354, height: 0.7168776371308017}
- {id: 5, label: LEG_B, length: 0.21745546900564255, volume: 0.1855038456524573, height: 0.24694092827004221}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
