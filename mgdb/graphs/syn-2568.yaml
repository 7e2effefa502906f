id: syn-2568
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24789277082174474, volume: 0.24228028503562946,
  height: 0.23100490196078427}
- {id: 1, label: LOWBODY, length: 0.084557883565671, volume: 0.20805441589289572,
  height: 0.5781250000000001}
- {id: 2, label: ARM_B, length: 0.14859705094582823, volume: 0.08065212697041677,
  height: 0.858912037037037}
- {id: 3, label: LEG_A, length: 0.23454192887776912, volume: 0.23979702008205572,
  height: 0.22736378205128202}
- {id: 4, label: BODY, length: 0.01781104995784084, volume: 0.02191751241632477, height: 0.6840277777777779}
- {id: 5, label: HEAD, length: 0.07313068645814622, volume: 0.10893975383286547, height: 0.7810185185185187}
- {id: 6, label: ARM_A, length: 0.19346862937299997, volume: 0.09835888576981214,
  height: 0.8170045045045046}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
