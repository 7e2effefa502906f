id: syn-1400
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17085638652757637, volume: 0.0917454638384871, height: 0.6784363177805799}
- {id: 1, label: LEG_B, length: 0.24084677906919774, volume: 0.2613084589828776, height: 0.23522683949675943}
- {id: 2, label: BODY, length: 0.08595574265377831, volume: 0.20866342959366216, height: 0.5911282545805207}
- {id: 3, label: HEAD, length: 0.08405955646077103, volume: 0.10184002044467161, height: 0.8760245901639345}
- {id: 4, label: LEG_A, length: 0.24425199379317683, volume: 0.24814720163557374,
  height: 0.23522683949675943}
- {id: 5, label: ARM_A, length: 0.17402954149549968, volume: 0.08829542550472783,
  height: 0.6763812993321189}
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
