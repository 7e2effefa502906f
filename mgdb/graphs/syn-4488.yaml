id: syn-4488
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2175
nodes:
- {id: 0, label: BODY_LEGS, length: 0.10068112235692536, volume: 0.2797366369228104,
  height: 0.5691761048190095}
- {id: 1, label: LEG_A, length: 0.19833334934257862, volume: 0.20982413583990303,
  height: 0.20491182516498974}
- {id: 2, label: LEG_B, length: 0.19363663551210272, volume: 0.18253486961795032,
  height: 0.2106373528758605}
- {id: 3, label: ARM_A, length: 0.09713880929955841, volume: 0.08204106384821971,
  height: 0.7623945147679324}
- {id: 4, label: ARM_B, length: 0.18659402970922156, volume: 0.10673135233474836,
  height: 0.8216340621403911}
- {id: 5, label: UNLABELED, length: 0.013188963292100491, volume: 0.006843974703283376,
  height: 0.6962025316455696}
- {id: 6, label: HEAD, length: 0.0838358194446421, volume: 0.09772156285194492, height: 0.8022151898734176}
- {id: 7, label: HEAD, length: 0.03935776196482863, volume: 0.013774581997747554,
  height: 0.8765822784810124}
- {id: 8, label: HEAD, length: 0.029505256376206462, volume: 0.012475093130035522,
  height: 0.8548523206751054}
- {id: 9, label: UNLABELED, length: 0.02123007864014201, volume: 0.004158364376678507,
  height: 0.8660337552742616}
- {id: 10, label: UNLABELED, length: 0.03649817406169354, volume: 0.004158364376678507,
  height: 0.9240506329113922}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 5]
- [3, 6]
- [3, 8]
- [3, 9]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
