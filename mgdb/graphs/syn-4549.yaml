id: syn-4549
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 915
nodes:
- {id: 0, label: LEG_B, length: 0.22949820499637397, volume: 0.1151663319654239, height: 0.24021526418786693}
- {id: 1, label: BODY_LEGS, length: 0.20513872468870442, volume: 0.3875840391163887,
  height: 0.5958904109589039}
- {id: 2, label: LEG_A, length: 0.2493055558724986, volume: 0.11272155767047934, height: 0.21232876712328771}
- {id: 3, label: HEAD_UPARM, length: 0.14312380576172617, volume: 0.2899676940539596,
  height: 0.8835616438356165}
- {id: 4, label: ARM_A, length: 0.17293370868069688, volume: 0.09456037719374835,
  height: 0.6301369863013699}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
