id: syn-4626
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2805
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2805
nodes:
- {id: 0, label: BODY_LEGS, length: 0.41890963712800633, volume: 0.6387615487693066,
  height: 0.44020424617038406}
- {id: 1, label: LOWBODY, length: 0.041343515100809455, volume: 0.030890753931871073,
  height: 0.8743169398907102}
- {id: 2, label: ARM_A, length: 0.2005300499225883, volume: 0.11249030256012411, height: 0.7330210772833724}
- {id: 3, label: ARM_B, length: 0.178086550891749, volume: 0.07518160660131179, height: 0.7122040072859744}
- {id: 4, label: BODY, length: 0.06868444127361172, volume: 0.025601241272304107,
  height: 0.8208864602307225}
- {id: 5, label: HEAD, length: 0.09244580568323507, volume: 0.11707454686508215, height: 0.9421675774134791}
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
