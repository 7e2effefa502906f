id: syn-4306
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 210
nodes:
- {id: 0, label: LEG_A, length: 0.26395390518459033, volume: 0.24715173485240807,
  height: 0.2680827886710239}
- {id: 1, label: LOWBODY, length: 0.06698119710943252, volume: 0.14539098912480578,
  height: 0.6760249554367203}
- {id: 2, label: ARM_A, length: 0.13728898958829008, volume: 0.08816675297773173,
  height: 0.7237851662404092}
- {id: 3, label: LEG_B, length: 0.2607111764054351, volume: 0.24236147074054892, height: 0.27450980392156865}
- {id: 4, label: BODY, length: 0.024961583688290417, volume: 0.04013464526152252,
  height: 0.7843137254901962}
- {id: 5, label: HEAD, length: 0.08309149426676313, volume: 0.1311496633868462, height: 0.9044117647058822}
- {id: 6, label: ARM_B, length: 0.16301165375719845, volume: 0.1056447436561367, height: 0.5810866013071896}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
