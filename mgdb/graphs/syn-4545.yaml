id: syn-4545
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.1929310801311477, volume: 0.09524644799158043, height: 0.9060794044665013}
- {id: 1, label: HEAD, length: 0.08024275557843628, volume: 0.11848798456411157, height: 0.9062130177514792}
- {id: 2, label: BODY_LEGS, length: 0.1199108688155033, volume: 0.3154709700052623,
  height: 0.6387820512820511}
- {id: 3, label: LEG_B, length: 0.19070998017784388, volume: 0.1752324153657253, height: 0.3193162393162393}
- {id: 4, label: ARM_A, length: 0.21631197546925057, volume: 0.11120855990177163,
  height: 0.7138221153846154}
- {id: 5, label: LEG_A, length: 0.1998933398278182, volume: 0.18435362217154885, height: 0.23154623154623158}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
