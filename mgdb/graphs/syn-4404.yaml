id: syn-4404
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1740
nodes:
- {id: 0, label: LEG_B, length: 0.2189406418416011, volume: 0.1630081828808936, height: 0.20825515947467166}
- {id: 1, label: BODY_LEGS, length: 0.12271280824792338, volume: 0.35653981036498245,
  height: 0.6153846153846153}
- {id: 2, label: LEG_A, length: 0.2105984263955409, volume: 0.15326665800753345, height: 0.20329670329670327}
- {id: 3, label: ARM_B, length: 0.18014080604260568, volume: 0.07637355500714378,
  height: 0.8276353276353279}
- {id: 4, label: BODY, length: 0.01959045998731933, volume: 0.027795817638654366,
  height: 0.7905982905982906}
- {id: 5, label: ARM_A, length: 0.16448925395248076, volume: 0.10559812962722431,
  height: 0.7971611721611721}
- {id: 6, label: HEAD, length: 0.08352760353252864, volume: 0.117417846473568, height: 0.9099715099715099}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
