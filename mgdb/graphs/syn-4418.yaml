id: syn-4418
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2160
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13978726956888612, volume: 0.3814834024896266,
  height: 0.6038148843026891}
- {id: 1, label: LEG_A, length: 0.21163853955734654, volume: 0.16312240663900415,
  height: 0.21473577235772356}
- {id: 2, label: LEG_B, length: 0.2147332983033107, volume: 0.16817946058091288, height: 0.20929747759016049}
- {id: 3, label: ARM_A, length: 0.18434607381660317, volume: 0.09465767634854771,
  height: 0.8800813008130081}
- {id: 4, label: HEAD, length: 0.0716621954502006, volume: 0.10931016597510373, height: 0.8588850174216028}
- {id: 5, label: ARM_B, length: 0.17783262330365293, volume: 0.08324688796680497,
  height: 0.6719512195121952}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
