id: syn-1698
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1593990402844317, volume: 0.11141928079571536, height: 0.6206131224857817}
- {id: 1, label: LOWBODY, length: 0.08161219283326293, volume: 0.18850420811017596,
  height: 0.5788857677902621}
- {id: 2, label: BODY, length: 0.02138747380350253, volume: 0.017119357306809486,
  height: 0.6891385767790261}
- {id: 3, label: HEAD, length: 0.06831942393669324, volume: 0.10941086457536342, height: 0.7752808988764045}
- {id: 4, label: ARM_A, length: 0.15932357816007733, volume: 0.08282325937260901,
  height: 0.8487158908507222}
- {id: 5, label: LEG_B, length: 0.2567642221363015, volume: 0.24875669472073447, height: 0.23174157303370785}
- {id: 6, label: LEG_A, length: 0.2531940688457308, volume: 0.24196633511859217, height: 0.23174157303370785}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
