id: syn-4033
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1440
nodes:
- {id: 0, label: ARM_B, length: 0.18567547382122526, volume: 0.10337195677646138,
  height: 0.8209043560606062}
- {id: 1, label: BODY, length: 0.06513219409408405, volume: 0.15935425074860043, height: 0.6259014423076923}
- {id: 2, label: LEG_B, length: 0.25033173685449983, volume: 0.25699778674651735,
  height: 0.29360465116279066}
- {id: 3, label: HEAD, length: 0.08023562586283821, volume: 0.11704205181616976, height: 0.8401227678571427}
- {id: 4, label: LEG_A, length: 0.24196059495288777, volume: 0.27262075250618406,
  height: 0.29651162790697677}
- {id: 5, label: ARM_A, length: 0.1766643744144648, volume: 0.0906132014060669, height: 0.665943287037037}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
