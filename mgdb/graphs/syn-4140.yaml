id: syn-4140
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.18733247181404997, volume: 0.10772833723653397,
  height: 0.7651201325600662}
- {id: 1, label: LOWBODY, length: 0.07236458381728683, volume: 0.1786747485879598,
  height: 0.6408450704225351}
- {id: 2, label: BODY, length: 0.01685297294674715, volume: 0.014189282270285165,
  height: 0.7535211267605633}
- {id: 3, label: HEAD, length: 0.08426486473373587, volume: 0.12398401983744319, height: 0.8802816901408451}
- {id: 4, label: LEG_B, length: 0.24411684620849033, volume: 0.24755475960876155,
  height: 0.2503201024327785}
- {id: 5, label: ARM_A, length: 0.15974057186933563, volume: 0.0896817743490839, height: 0.8956703182055294}
- {id: 6, label: LEG_A, length: 0.23532768861035425, volume: 0.2381870781099325, height: 0.2802816901408451}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
