id: syn-4075
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2520
nodes:
- {id: 0, label: ARM_A, length: 0.16817725293453625, volume: 0.11360977512023918,
  height: 0.6849112426035502}
- {id: 1, label: LEG_A, length: 0.21351614329180924, volume: 0.15559599636032756,
  height: 0.1957045803199649}
- {id: 2, label: HEAD, length: 0.08620434791890885, volume: 0.11217990380865722, height: 0.9030448717948717}
- {id: 3, label: BODY_LEGS, length: 0.1524258843146281, volume: 0.37410633043026126,
  height: 0.6155428933206711}
- {id: 4, label: ARM_B, length: 0.19533972323188661, volume: 0.09840114389704926,
  height: 0.7277777777777777}
- {id: 5, label: LEG_B, length: 0.18433664830823085, volume: 0.1461068503834655, height: 0.2373130341880342}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
