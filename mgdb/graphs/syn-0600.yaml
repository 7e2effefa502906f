id: syn-0600
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.10412678103156857, volume: 0.07993867717915022,
  height: 0.6772460937499999}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.12857268562485516, volume: 0.22875602277704768,
  height: 0.8589638157894736}
- {id: 2, label: LEG_B, length: 0.2832063090041825, volume: 0.2532851511169513, height: 0.2575383771929824}
- {id: 3, label: BODY, length: 0.08137381291454264, volume: 0.10687691633815154, height: 0.616970486111111}
- {id: 4, label: ARM_A, length: 0.11408626085350518, volume: 0.10348226018396844,
  height: 0.681857638888889}
- {id: 5, label: LEG_A, length: 0.2886341505713459, volume: 0.2276609724047306, height: 0.25736788617886175}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
