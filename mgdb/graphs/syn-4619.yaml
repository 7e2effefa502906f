id: syn-4619
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3885
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3885
nodes:
- {id: 0, label: LEG_B, length: 0.1940784823285709, volume: 0.1981196451588445, height: 0.23863636363636362}
- {id: 1, label: BODY, length: 0.11640580136861765, volume: 0.2628705739631511, height: 0.5627840909090909}
- {id: 2, label: LEG_A, length: 0.22808701331416262, volume: 0.21730229736901965,
  height: 0.22196969696969687}
- {id: 3, label: ARM_B, length: 0.19862873666913528, volume: 0.09796042156342408,
  height: 0.8132476076555024}
- {id: 4, label: HEAD, length: 0.08581554723272901, volume: 0.12533171582379254, height: 0.7666903409090908}
- {id: 5, label: ARM_A, length: 0.1769844190867845, volume: 0.09841534612176814, height: 0.7909425133689838}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
