id: syn-3312
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19267918777993803, volume: 0.16982589577515003,
  height: 0.7354975457385097}
- {id: 1, label: LEG_B, length: 0.21816071181690833, volume: 0.19175233228355815,
  height: 0.250281124497992}
- {id: 2, label: LOWBODY, length: 0.012781534799524458, volume: 0.01729158001069582,
  height: 0.5568942436412315}
- {id: 3, label: BODY, length: 0.06640238641734768, volume: 0.1262701289440846, height: 0.6633593196314671}
- {id: 4, label: HEAD, length: 0.086713700597392, volume: 0.12537881038683224, height: 0.8909321496512366}
- {id: 5, label: LOWBODY, length: 0.012781534799524466, volume: 0.01241903856438291,
  height: 0.5568942436412315}
- {id: 6, label: ARM_A, length: 0.19267918777993812, volume: 0.16940994711509894,
  height: 0.7354975457385096}
- {id: 7, label: LEG_A, length: 0.21780175600942678, volume: 0.18765226692019726,
  height: 0.250281124497992}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
