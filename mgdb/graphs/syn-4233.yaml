id: syn-4233
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_B, length: 0.1633636583638733, volume: 0.1015101772816809, height: 0.7706913339824732}
- {id: 1, label: LEG_B, length: 0.21591990660627242, volume: 0.176231122783979, height: 0.25316455696202533}
- {id: 2, label: BODY, length: 0.12526801581861463, volume: 0.3261982928430729, height: 0.6461199779856907}
- {id: 3, label: HEAD, length: 0.0826180586123621, volume: 0.1170059093893631, height: 0.9042721518987341}
- {id: 4, label: LEG_A, length: 0.22942865212543556, volume: 0.1728168089297439, height: 0.27151898734177216}
- {id: 5, label: ARM_A, length: 0.18340170847344203, volume: 0.10623768877216021,
  height: 0.7957223919685728}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
