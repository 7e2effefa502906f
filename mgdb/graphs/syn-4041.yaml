id: syn-4041
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1680
nodes:
- {id: 0, label: ARM_B, length: 0.1763648045645015, volume: 0.10164835164835165, height: 0.7759856630824371}
- {id: 1, label: HEAD, length: 0.08698043658560045, volume: 0.12218733647305076, height: 0.8181818181818182}
- {id: 2, label: LEG_B, length: 0.23981302492965947, volume: 0.2684458398744113, height: 0.24770965468639886}
- {id: 3, label: LOWBODY, length: 0.05602903047886497, volume: 0.1488749345892203,
  height: 0.5690235690235689}
- {id: 4, label: BODY, length: 0.014376021200175145, volume: 0.024071166928309785,
  height: 0.6801346801346801}
- {id: 5, label: ARM_A, length: 0.17471646329110105, volume: 0.07522239665096808,
  height: 0.8196022727272726}
- {id: 6, label: LEG_A, length: 0.2517202189500972, volume: 0.2595499738356881, height: 0.2540296582849773}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
