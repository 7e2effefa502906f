id: syn-2092
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.019080450510648356, volume: 0.001539171925504079,
  height: 0.6217948717948718}
- {id: 1, label: UNLABELED, length: 0.030510998141855154, volume: 0.0023087578882561182,
  height: 0.6089743589743588}
- {id: 2, label: ARM_B, length: 0.1586962643366397, volume: 0.10627982145605665, height: 0.7637362637362638}
- {id: 3, label: LEG_B, length: 0.23887776262421942, volume: 0.2551177466523011, height: 0.2764423076923077}
- {id: 4, label: BODY, length: 0.06973186094843904, volume: 0.15622595043866402, height: 0.6675213675213676}
- {id: 5, label: HEAD, length: 0.08808537877257758, volume: 0.1307526550715715, height: 0.8903133903133903}
- {id: 6, label: LEG_A, length: 0.2062132482475506, volume: 0.2361859319686009, height: 0.4682692307692307}
- {id: 7, label: ARM_A, length: 0.18880403641807036, volume: 0.11158996459904572,
  height: 0.7393162393162391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
