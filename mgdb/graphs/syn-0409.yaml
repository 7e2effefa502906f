id: syn-0409
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1851867734312165, volume: 0.09867152346260981, height: 0.8129629629629631}
- {id: 1, label: LEG_B, length: 0.2308976733637381, volume: 0.26794514677523035, height: 0.2727727727727728}
- {id: 2, label: BODY, length: 0.06561249573104808, volume: 0.15202485536747376, height: 0.5942760942760942}
- {id: 3, label: HEAD, length: 0.09486929826205384, volume: 0.12845511034926077, height: 0.8599537037037036}
- {id: 4, label: LEG_A, length: 0.2308976733637381, volume: 0.254446110992072, height: 0.2727727727727728}
- {id: 5, label: ARM_A, length: 0.19253608584820536, volume: 0.09845725305335332,
  height: 0.8123456790123458}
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
