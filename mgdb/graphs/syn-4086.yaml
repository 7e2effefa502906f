id: syn-4086
topology: ARM+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_B, length: 0.19557632604797665, volume: 0.18267371406471575,
  height: 0.6543378995433791}
- {id: 1, label: BODY, length: 0.09223633343706993, volume: 0.20252675003222895, height: 0.6573999462798819}
- {id: 2, label: HEAD, length: 0.08281441396041551, volume: 0.11795797344334148, height: 0.896404109589041}
- {id: 3, label: LEG_A, length: 0.22934282505620487, volume: 0.17016887972154182,
  height: 0.242280930637095}
- {id: 4, label: ARM_A, length: 0.16682371689807043, volume: 0.15276524429547506,
  height: 0.6748097412480973}
- {id: 5, label: LEG_A, length: 0.2332063846002627, volume: 0.1739074384426969, height: 0.25888183539369636}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
