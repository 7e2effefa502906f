id: syn-4557
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 15
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.12929903216596958, volume: 0.2546879126683687,
  height: 0.8979963570127504}
- {id: 1, label: ARM_A, length: 0.18147852323188016, volume: 0.10986882648120432,
  height: 0.6354098360655737}
- {id: 2, label: BODY, length: 0.05725478996004875, volume: 0.08618716436306013, height: 0.7131147540983606}
- {id: 3, label: LOWARM_A, length: 0.09801026517303972, volume: 0.08909234967866889,
  height: 0.6428571428571428}
- {id: 4, label: LEG_A, length: 0.2605580510559554, volume: 0.20283475658068492, height: 0.29648311615524725}
- {id: 5, label: LOWBODY, length: 0.016574422008165432, volume: 0.026762919271062592,
  height: 0.6357012750455373}
- {id: 6, label: LEG_B, length: 0.2568249164049409, volume: 0.2305660709569504, height: 0.31206616452518093}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
