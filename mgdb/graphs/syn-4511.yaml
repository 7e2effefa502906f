id: syn-4511
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_A, length: 0.2213068762583499, volume: 0.0949641561200106, height: 0.16674539442607467}
- {id: 1, label: HEAD_UPARM, length: 0.10368829917697936, volume: 0.17957341357642267,
  height: 0.9174569722514928}
- {id: 2, label: BODY_LEGS, length: 0.2685368963118, volume: 0.5156208514027789, height: 0.5893020221787345}
- {id: 3, label: ARM_A, length: 0.22722208377349495, volume: 0.11673599433578191,
  height: 0.7963144161774298}
- {id: 4, label: LEG_B, length: 0.17924584447937578, volume: 0.09310558456500574,
  height: 0.23630136986301373}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
