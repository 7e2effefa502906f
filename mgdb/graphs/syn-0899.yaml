id: syn-0899
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15273394520923012, volume: 0.08993797381116472,
  height: 0.6887152777777777}
- {id: 1, label: HEAD, length: 0.062040738566104675, volume: 0.11259476223294279,
  height: 0.8305555555555555}
- {id: 2, label: BODY, length: 0.01844050510021129, volume: 0.01455892487939352, height: 0.7374999999999999}
- {id: 3, label: LEG_B, length: 0.23172400863174286, volume: 0.22002067539627843,
  height: 0.2501016260162602}
- {id: 4, label: LOWBODY, length: 0.10044376529534331, volume: 0.23854238456237079,
  height: 0.6124999999999999}
- {id: 5, label: ARM_A, length: 0.19943752216981112, volume: 0.10535837353549275,
  height: 0.8881944444444442}
- {id: 6, label: LEG_A, length: 0.23517951502755657, volume: 0.218986905582357, height: 0.2387596899224806}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
