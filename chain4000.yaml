name: chain4000
blocks:
  src: {type: step, final: 1.0}
  g0: {type: gain, k: 1.0001}
  g1: {type: gain, k: 1.0001}
  g2: {type: gain, k: 1.0001}
  g3: {type: gain, k: 1.0001}
  g4: {type: gain, k: 1.0001}
  g5: {type: gain, k: 1.0001}
  g6: {type: gain, k: 1.0001}
  g7: {type: gain, k: 1.0001}
  g8: {type: gain, k: 1.0001}
  g9: {type: gain, k: 1.0001}
  g10: {type: gain, k: 1.0001}
  g11: {type: gain, k: 1.0001}
  g12: {type: gain, k: 1.0001}
  g13: {type: gain, k: 1.0001}
  g14: {type: gain, k: 1.0001}
  g15: {type: gain, k: 1.0001}
  g16: {type: gain, k: 1.0001}
  g17: {type: gain, k: 1.0001}
  g18: {type: gain, k: 1.0001}
  g19: {type: gain, k: 1.0001}
  g20: {type: gain, k: 1.0001}
  g21: {type: gain, k: 1.0001}
  g22: {type: gain, k: 1.0001}
  g23: {type: gain, k: 1.0001}
  g24: {type: gain, k: 1.0001}
  g25: {type: gain, k: 1.0001}
  g26: {type: gain, k: 1.0001}
  g27: {type: gain, k: 1.0001}
  g28: {type: gain, k: 1.0001}
  g29: {type: gain, k: 1.0001}
  g30: {type: gain, k: 1.0001}
  g31: {type: gain, k: 1.0001}
  g32: {type: gain, k: 1.0001}
  g33: {type: gain, k: 1.0001}
  g34: {type: gain, k: 1.0001}
  g35: {type: gain, k: 1.0001}
  g36: {type: gain, k: 1.0001}
  g37: {type: gain, k: 1.0001}
  g38: {type: gain, k: 1.0001}
  g39: {type: gain, k: 1.0001}
  g40: {type: gain, k: 1.0001}
  g41: {type: gain, k: 1.0001}
  g42: {type: gain, k: 1.0001}
  g43: {type: gain, k: 1.0001}
  g44: {type: gain, k: 1.0001}
  g45: {type: gain, k: 1.0001}
  g46: {type: gain, k: 1.0001}
  g47: {type: gain, k: 1.0001}
  g48: {type: gain, k: 1.0001}
  g49: {type: gain, k: 1.0001}
  g50: {type: gain, k: 1.0001}
  g51: {type: gain, k: 1.0001}
  g52: {type: gain, k: 1.0001}
  g53: {type: gain, k: 1.0001}
  g54: {type: gain, k: 1.0001}
  g55: {type: gain, k: 1.0001}
  g56: {type: gain, k: 1.0001}
  g57: {type: gain, k: 1.0001}
  g58: {type: gain, k: 1.0001}
  g59: {type: gain, k: 1.0001}
  g60: {type: gain, k: 1.0001}
  g61: {type: gain, k: 1.0001}
  g62: {type: gain, k: 1.0001}
  g63: {type: gain, k: 1.0001}
  g64: {type: gain, k: 1.0001}
  g65: {type: gain, k: 1.0001}
  g66: {type: gain, k: 1.0001}
  g67: {type: gain, k: 1.0001}
  g68: {type: gain, k: 1.0001}
  g69: {type: gain, k: 1.0001}
  g70: {type: gain, k: 1.0001}
  g71: {type: gain, k: 1.0001}
  g72: {type: gain, k: 1.0001}
  g73: {type: gain, k: 1.0001}
  g74: {type: gain, k: 1.0001}
  g75: {type: gain, k: 1.0001}
  g76: {type: gain, k: 1.0001}
  g77: {type: gain, k: 1.0001}
  g78: {type: gain, k: 1.0001}
  g79: {type: gain, k: 1.0001}
  g80: {type: gain, k: 1.0001}
  g81: {type: gain, k: 1.0001}
  g82: {type: gain, k: 1.0001}
  g83: {type: gain, k: 1.0001}
  g84: {type: gain, k: 1.0001}
  g85: {type: gain, k: 1.0001}
  g86: {type: gain, k: 1.0001}
  g87: {type: gain, k: 1.0001}
  g88: {type: gain, k: 1.0001}
  g89: {type: gain, k: 1.0001}
  g90: {type: gain, k: 1.0001}
  g91: {type: gain, k: 1.0001}
  g92: {type: gain, k: 1.0001}
  g93: {type: gain, k: 1.0001}
  g94: {type: gain, k: 1.0001}
  g95: {type: gain, k: 1.0001}
  g96: {type: gain, k: 1.0001}
  g97: {type: gain, k: 1.0001}
  g98: {type: gain, k: 1.0001}
  g99: {type: gain, k: 1.0001}
  g100: {type: gain, k: 1.0001}
  g101: {type: gain, k: 1.0001}
  g102: {type: gain, k: 1.0001}
  g103: {type: gain, k: 1.0001}
  g104: {type: gain, k: 1.0001}
  g105: {type: gain, k: 1.0001}
  g106: {type: gain, k: 1.0001}
  g107: {type: gain, k: 1.0001}
  g108: {type: gain, k: 1.0001}
  g109: {type: gain, k: 1.0001}
  g110: {type: gain, k: 1.0001}
  g111: {type: gain, k: 1.0001}
  g112: {type: gain, k: 1.0001}
  g113: {type: gain, k: 1.0001}
  g114: {type: gain, k: 1.0001}
  g115: {type: gain, k: 1.0001}
  g116: {type: gain, k: 1.0001}
  g117: {type: gain, k: 1.0001}
  g118: {type: gain, k: 1.0001}
  g119: {type: gain, k: 1.0001}
  g120: {type: gain, k: 1.0001}
  g121: {type: gain, k: 1.0001}
  g122: {type: gain, k: 1.0001}
  g123: {type: gain, k: 1.0001}
  g124: {type: gain, k: 1.0001}
  g125: {type: gain, k: 1.0001}
  g126: {type: gain, k: 1.0001}
  g127: {type: gain, k: 1.0001}
  g128: {type: gain, k: 1.0001}
  g129: {type: gain, k: 1.0001}
  g130: {type: gain, k: 1.0001}
  g131: {type: gain, k: 1.0001}
  g132: {type: gain, k: 1.0001}
  g133: {type: gain, k: 1.0001}
  g134: {type: gain, k: 1.0001}
  g135: {type: gain, k: 1.0001}
  g136: {type: gain, k: 1.0001}
  g137: {type: gain, k: 1.0001}
  g138: {type: gain, k: 1.0001}
  g139: {type: gain, k: 1.0001}
  g140: {type: gain, k: 1.0001}
  g141: {type: gain, k: 1.0001}
  g142: {type: gain, k: 1.0001}
  g143: {type: gain, k: 1.0001}
  g144: {type: gain, k: 1.0001}
  g145: {type: gain, k: 1.0001}
  g146: {type: gain, k: 1.0001}
  g147: {type: gain, k: 1.0001}
  g148: {type: gain, k: 1.0001}
  g149: {type: gain, k: 1.0001}
  g150: {type: gain, k: 1.0001}
  g151: {type: gain, k: 1.0001}
  g152: {type: gain, k: 1.0001}
  g153: {type: gain, k: 1.0001}
  g154: {type: gain, k: 1.0001}
  g155: {type: gain, k: 1.0001}
  g156: {type: gain, k: 1.0001}
  g157: {type: gain, k: 1.0001}
  g158: {type: gain, k: 1.0001}
  g159: {type: gain, k: 1.0001}
  g160: {type: gain, k: 1.0001}
  g161: {type: gain, k: 1.0001}
  g162: {type: gain, k: 1.0001}
  g163: {type: gain, k: 1.0001}
  g164: {type: gain, k: 1.0001}
  g165: {type: gain, k: 1.0001}
  g166: {type: gain, k: 1.0001}
  g167: {type: gain, k: 1.0001}
  g168: {type: gain, k: 1.0001}
  g169: {type: gain, k: 1.0001}
  g170: {type: gain, k: 1.0001}
  g171: {type: gain, k: 1.0001}
  g172: {type: gain, k: 1.0001}
  g173: {type: gain, k: 1.0001}
  g174: {type: gain, k: 1.0001}
  g175: {type: gain, k: 1.0001}
  g176: {type: gain, k: 1.0001}
  g177: {type: gain, k: 1.0001}
  g178: {type: gain, k: 1.0001}
  g179: {type: gain, k: 1.0001}
  g180: {type: gain, k: 1.0001}
  g181: {type: gain, k: 1.0001}
  g182: {type: gain, k: 1.0001}
  g183: {type: gain, k: 1.0001}
  g184: {type: gain, k: 1.0001}
  g185: {type: gain, k: 1.0001}
  g186: {type: gain, k: 1.0001}
  g187: {type: gain, k: 1.0001}
  g188: {type: gain, k: 1.0001}
  g189: {type: gain, k: 1.0001}
  g190: {type: gain, k: 1.0001}
  g191: {type: gain, k: 1.0001}
  g192: {type: gain, k: 1.0001}
  g193: {type: gain, k: 1.0001}
  g194: {type: gain, k: 1.0001}
  g195: {type: gain, k: 1.0001}
  g196: {type: gain, k: 1.0001}
  g197: {type: gain, k: 1.0001}
  g198: {type: gain, k: 1.0001}
  g199: {type: gain, k: 1.0001}
  g200: {type: gain, k: 1.0001}
  g201: {type: gain, k: 1.0001}
  g202: {type: gain, k: 1.0001}
  g203: {type: gain, k: 1.0001}
  g204: {type: gain, k: 1.0001}
  g205: {type: gain, k: 1.0001}
  g206: {type: gain, k: 1.0001}
  g207: {type: gain, k: 1.0001}
  g208: {type: gain, k: 1.0001}
  g209: {type: gain, k: 1.0001}
  g210: {type: gain, k: 1.0001}
  g211: {type: gain, k: 1.0001}
  g212: {type: gain, k: 1.0001}
  g213: {type: gain, k: 1.0001}
  g214: {type: gain, k: 1.0001}
  g215: {type: gain, k: 1.0001}
  g216: {type: gain, k: 1.0001}
  g217: {type: gain, k: 1.0001}
  g218: {type: gain, k: 1.0001}
  g219: {type: gain, k: 1.0001}
  g220: {type: gain, k: 1.0001}
  g221: {type: gain, k: 1.0001}
  g222: {type: gain, k: 1.0001}
  g223: {type: gain, k: 1.0001}
  g224: {type: gain, k: 1.0001}
  g225: {type: gain, k: 1.0001}
  g226: {type: gain, k: 1.0001}
  g227: {type: gain, k: 1.0001}
  g228: {type: gain, k: 1.0001}
  g229: {type: gain, k: 1.0001}
  g230: {type: gain, k: 1.0001}
  g231: {type: gain, k: 1.0001}
  g232: {type: gain, k: 1.0001}
  g233: {type: gain, k: 1.0001}
  g234: {type: gain, k: 1.0001}
  g235: {type: gain, k: 1.0001}
  g236: {type: gain, k: 1.0001}
  g237: {type: gain, k: 1.0001}
  g238: {type: gain, k: 1.0001}
  g239: {type: gain, k: 1.0001}
  g240: {type: gain, k: 1.0001}
  g241: {type: gain, k: 1.0001}
  g242: {type: gain, k: 1.0001}
  g243: {type: gain, k: 1.0001}
  g244: {type: gain, k: 1.0001}
  g245: {type: gain, k: 1.0001}
  g246: {type: gain, k: 1.0001}
  g247: {type: gain, k: 1.0001}
  g248: {type: gain, k: 1.0001}
  g249: {type: gain, k: 1.0001}
  g250: {type: gain, k: 1.0001}
  g251: {type: gain, k: 1.0001}
  g252: {type: gain, k: 1.0001}
  g253: {type: gain, k: 1.0001}
  g254: {type: gain, k: 1.0001}
  g255: {type: gain, k: 1.0001}
  g256: {type: gain, k: 1.0001}
  g257: {type: gain, k: 1.0001}
  g258: {type: gain, k: 1.0001}
  g259: {type: gain, k: 1.0001}
  g260: {type: gain, k: 1.0001}
  g261: {type: gain, k: 1.0001}
  g262: {type: gain, k: 1.0001}
  g263: {type: gain, k: 1.0001}
  g264: {type: gain, k: 1.0001}
  g265: {type: gain, k: 1.0001}
  g266: {type: gain, k: 1.0001}
  g267: {type: gain, k: 1.0001}
  g268: {type: gain, k: 1.0001}
  g269: {type: gain, k: 1.0001}
  g270: {type: gain, k: 1.0001}
  g271: {type: gain, k: 1.0001}
  g272: {type: gain, k: 1.0001}
  g273: {type: gain, k: 1.0001}
  g274: {type: gain, k: 1.0001}
  g275: {type: gain, k: 1.0001}
  g276: {type: gain, k: 1.0001}
  g277: {type: gain, k: 1.0001}
  g278: {type: gain, k: 1.0001}
  g279: {type: gain, k: 1.0001}
  g280: {type: gain, k: 1.0001}
  g281: {type: gain, k: 1.0001}
  g282: {type: gain, k: 1.0001}
  g283: {type: gain, k: 1.0001}
  g284: {type: gain, k: 1.0001}
  g285: {type: gain, k: 1.0001}
  g286: {type: gain, k: 1.0001}
  g287: {type: gain, k: 1.0001}
  g288: {type: gain, k: 1.0001}
  g289: {type: gain, k: 1.0001}
  g290: {type: gain, k: 1.0001}
  g291: {type: gain, k: 1.0001}
  g292: {type: gain, k: 1.0001}
  g293: {type: gain, k: 1.0001}
  g294: {type: gain, k: 1.0001}
  g295: {type: gain, k: 1.0001}
  g296: {type: gain, k: 1.0001}
  g297: {type: gain, k: 1.0001}
  g298: {type: gain, k: 1.0001}
  g299: {type: gain, k: 1.0001}
  g300: {type: gain, k: 1.0001}
  g301: {type: gain, k: 1.0001}
  g302: {type: gain, k: 1.0001}
  g303: {type: gain, k: 1.0001}
  g304: {type: gain, k: 1.0001}
  g305: {type: gain, k: 1.0001}
  g306: {type: gain, k: 1.0001}
  g307: {type: gain, k: 1.0001}
  g308: {type: gain, k: 1.0001}
  g309: {type: gain, k: 1.0001}
  g310: {type: gain, k: 1.0001}
  g311: {type: gain, k: 1.0001}
  g312: {type: gain, k: 1.0001}
  g313: {type: gain, k: 1.0001}
  g314: {type: gain, k: 1.0001}
  g315: {type: gain, k: 1.0001}
  g316: {type: gain, k: 1.0001}
  g317: {type: gain, k: 1.0001}
  g318: {type: gain, k: 1.0001}
  g319: {type: gain, k: 1.0001}
  g320: {type: gain, k: 1.0001}
  g321: {type: gain, k: 1.0001}
  g322: {type: gain, k: 1.0001}
  g323: {type: gain, k: 1.0001}
  g324: {type: gain, k: 1.0001}
  g325: {type: gain, k: 1.0001}
  g326: {type: gain, k: 1.0001}
  g327: {type: gain, k: 1.0001}
  g328: {type: gain, k: 1.0001}
  g329: {type: gain, k: 1.0001}
  g330: {type: gain, k: 1.0001}
  g331: {type: gain, k: 1.0001}
  g332: {type: gain, k: 1.0001}
  g333: {type: gain, k: 1.0001}
  g334: {type: gain, k: 1.0001}
  g335: {type: gain, k: 1.0001}
  g336: {type: gain, k: 1.0001}
  g337: {type: gain, k: 1.0001}
  g338: {type: gain, k: 1.0001}
  g339: {type: gain, k: 1.0001}
  g340: {type: gain, k: 1.0001}
  g341: {type: gain, k: 1.0001}
  g342: {type: gain, k: 1.0001}
  g343: {type: gain, k: 1.0001}
  g344: {type: gain, k: 1.0001}
  g345: {type: gain, k: 1.0001}
  g346: {type: gain, k: 1.0001}
  g347: {type: gain, k: 1.0001}
  g348: {type: gain, k: 1.0001}
  g349: {type: gain, k: 1.0001}
  g350: {type: gain, k: 1.0001}
  g351: {type: gain, k: 1.0001}
  g352: {type: gain, k: 1.0001}
  g353: {type: gain, k: 1.0001}
  g354: {type: gain, k: 1.0001}
  g355: {type: gain, k: 1.0001}
  g356: {type: gain, k: 1.0001}
  g357: {type: gain, k: 1.0001}
  g358: {type: gain, k: 1.0001}
  g359: {type: gain, k: 1.0001}
  g360: {type: gain, k: 1.0001}
  g361: {type: gain, k: 1.0001}
  g362: {type: gain, k: 1.0001}
  g363: {type: gain, k: 1.0001}
  g364: {type: gain, k: 1.0001}
  g365: {type: gain, k: 1.0001}
  g366: {type: gain, k: 1.0001}
  g367: {type: gain, k: 1.0001}
  g368: {type: gain, k: 1.0001}
  g369: {type: gain, k: 1.0001}
  g370: {type: gain, k: 1.0001}
  g371: {type: gain, k: 1.0001}
  g372: {type: gain, k: 1.0001}
  g373: {type: gain, k: 1.0001}
  g374: {type: gain, k: 1.0001}
  g375: {type: gain, k: 1.0001}
  g376: {type: gain, k: 1.0001}
  g377: {type: gain, k: 1.0001}
  g378: {type: gain, k: 1.0001}
  g379: {type: gain, k: 1.0001}
  g380: {type: gain, k: 1.0001}
  g381: {type: gain, k: 1.0001}
  g382: {type: gain, k: 1.0001}
  g383: {type: gain, k: 1.0001}
  g384: {type: gain, k: 1.0001}
  g385: {type: gain, k: 1.0001}
  g386: {type: gain, k: 1.0001}
  g387: {type: gain, k: 1.0001}
  g388: {type: gain, k: 1.0001}
  g389: {type: gain, k: 1.0001}
  g390: {type: gain, k: 1.0001}
  g391: {type: gain, k: 1.0001}
  g392: {type: gain, k: 1.0001}
  g393: {type: gain, k: 1.0001}
  g394: {type: gain, k: 1.0001}
  g395: {type: gain, k: 1.0001}
  g396: {type: gain, k: 1.0001}
  g397: {type: gain, k: 1.0001}
  g398: {type: gain, k: 1.0001}
  g399: {type: gain, k: 1.0001}
  g400: {type: gain, k: 1.0001}
  g401: {type: gain, k: 1.0001}
  g402: {type: gain, k: 1.0001}
  g403: {type: gain, k: 1.0001}
  g404: {type: gain, k: 1.0001}
  g405: {type: gain, k: 1.0001}
  g406: {type: gain, k: 1.0001}
  g407: {type: gain, k: 1.0001}
  g408: {type: gain, k: 1.0001}
  g409: {type: gain, k: 1.0001}
  g410: {type: gain, k: 1.0001}
  g411: {type: gain, k: 1.0001}
  g412: {type: gain, k: 1.0001}
  g413: {type: gain, k: 1.0001}
  g414: {type: gain, k: 1.0001}
  g415: {type: gain, k: 1.0001}
  g416: {type: gain, k: 1.0001}
  g417: {type: gain, k: 1.0001}
  g418: {type: gain, k: 1.0001}
  g419: {type: gain, k: 1.0001}
  g420: {type: gain, k: 1.0001}
  g421: {type: gain, k: 1.0001}
  g422: {type: gain, k: 1.0001}
  g423: {type: gain, k: 1.0001}
  g424: {type: gain, k: 1.0001}
  g425: {type: gain, k: 1.0001}
  g426: {type: gain, k: 1.0001}
  g427: {type: gain, k: 1.0001}
  g428: {type: gain, k: 1.0001}
  g429: {type: gain, k: 1.0001}
  g430: {type: gain, k: 1.0001}
  g431: {type: gain, k: 1.0001}
  g432: {type: gain, k: 1.0001}
  g433: {type: gain, k: 1.0001}
  g434: {type: gain, k: 1.0001}
  g435: {type: gain, k: 1.0001}
  g436: {type: gain, k: 1.0001}
  g437: {type: gain, k: 1.0001}
  g438: {type: gain, k: 1.0001}
  g439: {type: gain, k: 1.0001}
  g440: {type: gain, k: 1.0001}
  g441: {type: gain, k: 1.0001}
  g442: {type: gain, k: 1.0001}
  g443: {type: gain, k: 1.0001}
  g444: {type: gain, k: 1.0001}
  g445: {type: gain, k: 1.0001}
  g446: {type: gain, k: 1.0001}
  g447: {type: gain, k: 1.0001}
  g448: {type: gain, k: 1.0001}
  g449: {type: gain, k: 1.0001}
  g450: {type: gain, k: 1.0001}
  g451: {type: gain, k: 1.0001}
  g452: {type: gain, k: 1.0001}
  g453: {type: gain, k: 1.0001}
  g454: {type: gain, k: 1.0001}
  g455: {type: gain, k: 1.0001}
  g456: {type: gain, k: 1.0001}
  g457: {type: gain, k: 1.0001}
  g458: {type: gain, k: 1.0001}
  g459: {type: gain, k: 1.0001}
  g460: {type: gain, k: 1.0001}
  g461: {type: gain, k: 1.0001}
  g462: {type: gain, k: 1.0001}
  g463: {type: gain, k: 1.0001}
  g464: {type: gain, k: 1.0001}
  g465: {type: gain, k: 1.0001}
  g466: {type: gain, k: 1.0001}
  g467: {type: gain, k: 1.0001}
  g468: {type: gain, k: 1.0001}
  g469: {type: gain, k: 1.0001}
  g470: {type: gain, k: 1.0001}
  g471: {type: gain, k: 1.0001}
  g472: {type: gain, k: 1.0001}
  g473: {type: gain, k: 1.0001}
  g474: {type: gain, k: 1.0001}
  g475: {type: gain, k: 1.0001}
  g476: {type: gain, k: 1.0001}
  g477: {type: gain, k: 1.0001}
  g478: {type: gain, k: 1.0001}
  g479: {type: gain, k: 1.0001}
  g480: {type: gain, k: 1.0001}
  g481: {type: gain, k: 1.0001}
  g482: {type: gain, k: 1.0001}
  g483: {type: gain, k: 1.0001}
  g484: {type: gain, k: 1.0001}
  g485: {type: gain, k: 1.0001}
  g486: {type: gain, k: 1.0001}
  g487: {type: gain, k: 1.0001}
  g488: {type: gain, k: 1.0001}
  g489: {type: gain, k: 1.0001}
  g490: {type: gain, k: 1.0001}
  g491: {type: gain, k: 1.0001}
  g492: {type: gain, k: 1.0001}
  g493: {type: gain, k: 1.0001}
  g494: {type: gain, k: 1.0001}
  g495: {type: gain, k: 1.0001}
  g496: {type: gain, k: 1.0001}
  g497: {type: gain, k: 1.0001}
  g498: {type: gain, k: 1.0001}
  g499: {type: gain, k: 1.0001}
  g500: {type: gain, k: 1.0001}
  g501: {type: gain, k: 1.0001}
  g502: {type: gain, k: 1.0001}
  g503: {type: gain, k: 1.0001}
  g504: {type: gain, k: 1.0001}
  g505: {type: gain, k: 1.0001}
  g506: {type: gain, k: 1.0001}
  g507: {type: gain, k: 1.0001}
  g508: {type: gain, k: 1.0001}
  g509: {type: gain, k: 1.0001}
  g510: {type: gain, k: 1.0001}
  g511: {type: gain, k: 1.0001}
  g512: {type: gain, k: 1.0001}
  g513: {type: gain, k: 1.0001}
  g514: {type: gain, k: 1.0001}
  g515: {type: gain, k: 1.0001}
  g516: {type: gain, k: 1.0001}
  g517: {type: gain, k: 1.0001}
  g518: {type: gain, k: 1.0001}
  g519: {type: gain, k: 1.0001}
  g520: {type: gain, k: 1.0001}
  g521: {type: gain, k: 1.0001}
  g522: {type: gain, k: 1.0001}
  g523: {type: gain, k: 1.0001}
  g524: {type: gain, k: 1.0001}
  g525: {type: gain, k: 1.0001}
  g526: {type: gain, k: 1.0001}
  g527: {type: gain, k: 1.0001}
  g528: {type: gain, k: 1.0001}
  g529: {type: gain, k: 1.0001}
  g530: {type: gain, k: 1.0001}
  g531: {type: gain, k: 1.0001}
  g532: {type: gain, k: 1.0001}
  g533: {type: gain, k: 1.0001}
  g534: {type: gain, k: 1.0001}
  g535: {type: gain, k: 1.0001}
  g536: {type: gain, k: 1.0001}
  g537: {type: gain, k: 1.0001}
  g538: {type: gain, k: 1.0001}
  g539: {type: gain, k: 1.0001}
  g540: {type: gain, k: 1.0001}
  g541: {type: gain, k: 1.0001}
  g542: {type: gain, k: 1.0001}
  g543: {type: gain, k: 1.0001}
  g544: {type: gain, k: 1.0001}
  g545: {type: gain, k: 1.0001}
  g546: {type: gain, k: 1.0001}
  g547: {type: gain, k: 1.0001}
  g548: {type: gain, k: 1.0001}
  g549: {type: gain, k: 1.0001}
  g550: {type: gain, k: 1.0001}
  g551: {type: gain, k: 1.0001}
  g552: {type: gain, k: 1.0001}
  g553: {type: gain, k: 1.0001}
  g554: {type: gain, k: 1.0001}
  g555: {type: gain, k: 1.0001}
  g556: {type: gain, k: 1.0001}
  g557: {type: gain, k: 1.0001}
  g558: {type: gain, k: 1.0001}
  g559: {type: gain, k: 1.0001}
  g560: {type: gain, k: 1.0001}
  g561: {type: gain, k: 1.0001}
  g562: {type: gain, k: 1.0001}
  g563: {type: gain, k: 1.0001}
  g564: {type: gain, k: 1.0001}
  g565: {type: gain, k: 1.0001}
  g566: {type: gain, k: 1.0001}
  g567: {type: gain, k: 1.0001}
  g568: {type: gain, k: 1.0001}
  g569: {type: gain, k: 1.0001}
  g570: {type: gain, k: 1.0001}
  g571: {type: gain, k: 1.0001}
  g572: {type: gain, k: 1.0001}
  g573: {type: gain, k: 1.0001}
  g574: {type: gain, k: 1.0001}
  g575: {type: gain, k: 1.0001}
  g576: {type: gain, k: 1.0001}
  g577: {type: gain, k: 1.0001}
  g578: {type: gain, k: 1.0001}
  g579: {type: gain, k: 1.0001}
  g580: {type: gain, k: 1.0001}
  g581: {type: gain, k: 1.0001}
  g582: {type: gain, k: 1.0001}
  g583: {type: gain, k: 1.0001}
  g584: {type: gain, k: 1.0001}
  g585: {type: gain, k: 1.0001}
  g586: {type: gain, k: 1.0001}
  g587: {type: gain, k: 1.0001}
  g588: {type: gain, k: 1.0001}
  g589: {type: gain, k: 1.0001}
  g590: {type: gain, k: 1.0001}
  g591: {type: gain, k: 1.0001}
  g592: {type: gain, k: 1.0001}
  g593: {type: gain, k: 1.0001}
  g594: {type: gain, k: 1.0001}
  g595: {type: gain, k: 1.0001}
  g596: {type: gain, k: 1.0001}
  g597: {type: gain, k: 1.0001}
  g598: {type: gain, k: 1.0001}
  g599: {type: gain, k: 1.0001}
  g600: {type: gain, k: 1.0001}
  g601: {type: gain, k: 1.0001}
  g602: {type: gain, k: 1.0001}
  g603: {type: gain, k: 1.0001}
  g604: {type: gain, k: 1.0001}
  g605: {type: gain, k: 1.0001}
  g606: {type: gain, k: 1.0001}
  g607: {type: gain, k: 1.0001}
  g608: {type: gain, k: 1.0001}
  g609: {type: gain, k: 1.0001}
  g610: {type: gain, k: 1.0001}
  g611: {type: gain, k: 1.0001}
  g612: {type: gain, k: 1.0001}
  g613: {type: gain, k: 1.0001}
  g614: {type: gain, k: 1.0001}
  g615: {type: gain, k: 1.0001}
  g616: {type: gain, k: 1.0001}
  g617: {type: gain, k: 1.0001}
  g618: {type: gain, k: 1.0001}
  g619: {type: gain, k: 1.0001}
  g620: {type: gain, k: 1.0001}
  g621: {type: gain, k: 1.0001}
  g622: {type: gain, k: 1.0001}
  g623: {type: gain, k: 1.0001}
  g624: {type: gain, k: 1.0001}
  g625: {type: gain, k: 1.0001}
  g626: {type: gain, k: 1.0001}
  g627: {type: gain, k: 1.0001}
  g628: {type: gain, k: 1.0001}
  g629: {type: gain, k: 1.0001}
  g630: {type: gain, k: 1.0001}
  g631: {type: gain, k: 1.0001}
  g632: {type: gain, k: 1.0001}
  g633: {type: gain, k: 1.0001}
  g634: {type: gain, k: 1.0001}
  g635: {type: gain, k: 1.0001}
  g636: {type: gain, k: 1.0001}
  g637: {type: gain, k: 1.0001}
  g638: {type: gain, k: 1.0001}
  g639: {type: gain, k: 1.0001}
  g640: {type: gain, k: 1.0001}
  g641: {type: gain, k: 1.0001}
  g642: {type: gain, k: 1.0001}
  g643: {type: gain, k: 1.0001}
  g644: {type: gain, k: 1.0001}
  g645: {type: gain, k: 1.0001}
  g646: {type: gain, k: 1.0001}
  g647: {type: gain, k: 1.0001}
  g648: {type: gain, k: 1.0001}
  g649: {type: gain, k: 1.0001}
  g650: {type: gain, k: 1.0001}
  g651: {type: gain, k: 1.0001}
  g652: {type: gain, k: 1.0001}
  g653: {type: gain, k: 1.0001}
  g654: {type: gain, k: 1.0001}
  g655: {type: gain, k: 1.0001}
  g656: {type: gain, k: 1.0001}
  g657: {type: gain, k: 1.0001}
  g658: {type: gain, k: 1.0001}
  g659: {type: gain, k: 1.0001}
  g660: {type: gain, k: 1.0001}
  g661: {type: gain, k: 1.0001}
  g662: {type: gain, k: 1.0001}
  g663: {type: gain, k: 1.0001}
  g664: {type: gain, k: 1.0001}
  g665: {type: gain, k: 1.0001}
  g666: {type: gain, k: 1.0001}
  g667: {type: gain, k: 1.0001}
  g668: {type: gain, k: 1.0001}
  g669: {type: gain, k: 1.0001}
  g670: {type: gain, k: 1.0001}
  g671: {type: gain, k: 1.0001}
  g672: {type: gain, k: 1.0001}
  g673: {type: gain, k: 1.0001}
  g674: {type: gain, k: 1.0001}
  g675: {type: gain, k: 1.0001}
  g676: {type: gain, k: 1.0001}
  g677: {type: gain, k: 1.0001}
  g678: {type: gain, k: 1.0001}
  g679: {type: gain, k: 1.0001}
  g680: {type: gain, k: 1.0001}
  g681: {type: gain, k: 1.0001}
  g682: {type: gain, k: 1.0001}
  g683: {type: gain, k: 1.0001}
  g684: {type: gain, k: 1.0001}
  g685: {type: gain, k: 1.0001}
  g686: {type: gain, k: 1.0001}
  g687: {type: gain, k: 1.0001}
  g688: {type: gain, k: 1.0001}
  g689: {type: gain, k: 1.0001}
  g690: {type: gain, k: 1.0001}
  g691: {type: gain, k: 1.0001}
  g692: {type: gain, k: 1.0001}
  g693: {type: gain, k: 1.0001}
  g694: {type: gain, k: 1.0001}
  g695: {type: gain, k: 1.0001}
  g696: {type: gain, k: 1.0001}
  g697: {type: gain, k: 1.0001}
  g698: {type: gain, k: 1.0001}
  g699: {type: gain, k: 1.0001}
  g700: {type: gain, k: 1.0001}
  g701: {type: gain, k: 1.0001}
  g702: {type: gain, k: 1.0001}
  g703: {type: gain, k: 1.0001}
  g704: {type: gain, k: 1.0001}
  g705: {type: gain, k: 1.0001}
  g706: {type: gain, k: 1.0001}
  g707: {type: gain, k: 1.0001}
  g708: {type: gain, k: 1.0001}
  g709: {type: gain, k: 1.0001}
  g710: {type: gain, k: 1.0001}
  g711: {type: gain, k: 1.0001}
  g712: {type: gain, k: 1.0001}
  g713: {type: gain, k: 1.0001}
  g714: {type: gain, k: 1.0001}
  g715: {type: gain, k: 1.0001}
  g716: {type: gain, k: 1.0001}
  g717: {type: gain, k: 1.0001}
  g718: {type: gain, k: 1.0001}
  g719: {type: gain, k: 1.0001}
  g720: {type: gain, k: 1.0001}
  g721: {type: gain, k: 1.0001}
  g722: {type: gain, k: 1.0001}
  g723: {type: gain, k: 1.0001}
  g724: {type: gain, k: 1.0001}
  g725: {type: gain, k: 1.0001}
  g726: {type: gain, k: 1.0001}
  g727: {type: gain, k: 1.0001}
  g728: {type: gain, k: 1.0001}
  g729: {type: gain, k: 1.0001}
  g730: {type: gain, k: 1.0001}
  g731: {type: gain, k: 1.0001}
  g732: {type: gain, k: 1.0001}
  g733: {type: gain, k: 1.0001}
  g734: {type: gain, k: 1.0001}
  g735: {type: gain, k: 1.0001}
  g736: {type: gain, k: 1.0001}
  g737: {type: gain, k: 1.0001}
  g738: {type: gain, k: 1.0001}
  g739: {type: gain, k: 1.0001}
  g740: {type: gain, k: 1.0001}
  g741: {type: gain, k: 1.0001}
  g742: {type: gain, k: 1.0001}
  g743: {type: gain, k: 1.0001}
  g744: {type: gain, k: 1.0001}
  g745: {type: gain, k: 1.0001}
  g746: {type: gain, k: 1.0001}
  g747: {type: gain, k: 1.0001}
  g748: {type: gain, k: 1.0001}
  g749: {type: gain, k: 1.0001}
  g750: {type: gain, k: 1.0001}
  g751: {type: gain, k: 1.0001}
  g752: {type: gain, k: 1.0001}
  g753: {type: gain, k: 1.0001}
  g754: {type: gain, k: 1.0001}
  g755: {type: gain, k: 1.0001}
  g756: {type: gain, k: 1.0001}
  g757: {type: gain, k: 1.0001}
  g758: {type: gain, k: 1.0001}
  g759: {type: gain, k: 1.0001}
  g760: {type: gain, k: 1.0001}
  g761: {type: gain, k: 1.0001}
  g762: {type: gain, k: 1.0001}
  g763: {type: gain, k: 1.0001}
  g764: {type: gain, k: 1.0001}
  g765: {type: gain, k: 1.0001}
  g766: {type: gain, k: 1.0001}
  g767: {type: gain, k: 1.0001}
  g768: {type: gain, k: 1.0001}
  g769: {type: gain, k: 1.0001}
  g770: {type: gain, k: 1.0001}
  g771: {type: gain, k: 1.0001}
  g772: {type: gain, k: 1.0001}
  g773: {type: gain, k: 1.0001}
  g774: {type: gain, k: 1.0001}
  g775: {type: gain, k: 1.0001}
  g776: {type: gain, k: 1.0001}
  g777: {type: gain, k: 1.0001}
  g778: {type: gain, k: 1.0001}
  g779: {type: gain, k: 1.0001}
  g780: {type: gain, k: 1.0001}
  g781: {type: gain, k: 1.0001}
  g782: {type: gain, k: 1.0001}
  g783: {type: gain, k: 1.0001}
  g784: {type: gain, k: 1.0001}
  g785: {type: gain, k: 1.0001}
  g786: {type: gain, k: 1.0001}
  g787: {type: gain, k: 1.0001}
  g788: {type: gain, k: 1.0001}
  g789: {type: gain, k: 1.0001}
  g790: {type: gain, k: 1.0001}
  g791: {type: gain, k: 1.0001}
  g792: {type: gain, k: 1.0001}
  g793: {type: gain, k: 1.0001}
  g794: {type: gain, k: 1.0001}
  g795: {type: gain, k: 1.0001}
  g796: {type: gain, k: 1.0001}
  g797: {type: gain, k: 1.0001}
  g798: {type: gain, k: 1.0001}
  g799: {type: gain, k: 1.0001}
  g800: {type: gain, k: 1.0001}
  g801: {type: gain, k: 1.0001}
  g802: {type: gain, k: 1.0001}
  g803: {type: gain, k: 1.0001}
  g804: {type: gain, k: 1.0001}
  g805: {type: gain, k: 1.0001}
  g806: {type: gain, k: 1.0001}
  g807: {type: gain, k: 1.0001}
  g808: {type: gain, k: 1.0001}
  g809: {type: gain, k: 1.0001}
  g810: {type: gain, k: 1.0001}
  g811: {type: gain, k: 1.0001}
  g812: {type: gain, k: 1.0001}
  g813: {type: gain, k: 1.0001}
  g814: {type: gain, k: 1.0001}
  g815: {type: gain, k: 1.0001}
  g816: {type: gain, k: 1.0001}
  g817: {type: gain, k: 1.0001}
  g818: {type: gain, k: 1.0001}
  g819: {type: gain, k: 1.0001}
  g820: {type: gain, k: 1.0001}
  g821: {type: gain, k: 1.0001}
  g822: {type: gain, k: 1.0001}
  g823: {type: gain, k: 1.0001}
  g824: {type: gain, k: 1.0001}
  g825: {type: gain, k: 1.0001}
  g826: {type: gain, k: 1.0001}
  g827: {type: gain, k: 1.0001}
  g828: {type: gain, k: 1.0001}
  g829: {type: gain, k: 1.0001}
  g830: {type: gain, k: 1.0001}
  g831: {type: gain, k: 1.0001}
  g832: {type: gain, k: 1.0001}
  g833: {type: gain, k: 1.0001}
  g834: {type: gain, k: 1.0001}
  g835: {type: gain, k: 1.0001}
  g836: {type: gain, k: 1.0001}
  g837: {type: gain, k: 1.0001}
  g838: {type: gain, k: 1.0001}
  g839: {type: gain, k: 1.0001}
  g840: {type: gain, k: 1.0001}
  g841: {type: gain, k: 1.0001}
  g842: {type: gain, k: 1.0001}
  g843: {type: gain, k: 1.0001}
  g844: {type: gain, k: 1.0001}
  g845: {type: gain, k: 1.0001}
  g846: {type: gain, k: 1.0001}
  g847: {type: gain, k: 1.0001}
  g848: {type: gain, k: 1.0001}
  g849: {type: gain, k: 1.0001}
  g850: {type: gain, k: 1.0001}
  g851: {type: gain, k: 1.0001}
  g852: {type: gain, k: 1.0001}
  g853: {type: gain, k: 1.0001}
  g854: {type: gain, k: 1.0001}
  g855: {type: gain, k: 1.0001}
  g856: {type: gain, k: 1.0001}
  g857: {type: gain, k: 1.0001}
  g858: {type: gain, k: 1.0001}
  g859: {type: gain, k: 1.0001}
  g860: {type: gain, k: 1.0001}
  g861: {type: gain, k: 1.0001}
  g862: {type: gain, k: 1.0001}
  g863: {type: gain, k: 1.0001}
  g864: {type: gain, k: 1.0001}
  g865: {type: gain, k: 1.0001}
  g866: {type: gain, k: 1.0001}
  g867: {type: gain, k: 1.0001}
  g868: {type: gain, k: 1.0001}
  g869: {type: gain, k: 1.0001}
  g870: {type: gain, k: 1.0001}
  g871: {type: gain, k: 1.0001}
  g872: {type: gain, k: 1.0001}
  g873: {type: gain, k: 1.0001}
  g874: {type: gain, k: 1.0001}
  g875: {type: gain, k: 1.0001}
  g876: {type: gain, k: 1.0001}
  g877: {type: gain, k: 1.0001}
  g878: {type: gain, k: 1.0001}
  g879: {type: gain, k: 1.0001}
  g880: {type: gain, k: 1.0001}
  g881: {type: gain, k: 1.0001}
  g882: {type: gain, k: 1.0001}
  g883: {type: gain, k: 1.0001}
  g884: {type: gain, k: 1.0001}
  g885: {type: gain, k: 1.0001}
  g886: {type: gain, k: 1.0001}
  g887: {type: gain, k: 1.0001}
  g888: {type: gain, k: 1.0001}
  g889: {type: gain, k: 1.0001}
  g890: {type: gain, k: 1.0001}
  g891: {type: gain, k: 1.0001}
  g892: {type: gain, k: 1.0001}
  g893: {type: gain, k: 1.0001}
  g894: {type: gain, k: 1.0001}
  g895: {type: gain, k: 1.0001}
  g896: {type: gain, k: 1.0001}
  g897: {type: gain, k: 1.0001}
  g898: {type: gain, k: 1.0001}
  g899: {type: gain, k: 1.0001}
  g900: {type: gain, k: 1.0001}
  g901: {type: gain, k: 1.0001}
  g902: {type: gain, k: 1.0001}
  g903: {type: gain, k: 1.0001}
  g904: {type: gain, k: 1.0001}
  g905: {type: gain, k: 1.0001}
  g906: {type: gain, k: 1.0001}
  g907: {type: gain, k: 1.0001}
  g908: {type: gain, k: 1.0001}
  g909: {type: gain, k: 1.0001}
  g910: {type: gain, k: 1.0001}
  g911: {type: gain, k: 1.0001}
  g912: {type: gain, k: 1.0001}
  g913: {type: gain, k: 1.0001}
  g914: {type: gain, k: 1.0001}
  g915: {type: gain, k: 1.0001}
  g916: {type: gain, k: 1.0001}
  g917: {type: gain, k: 1.0001}
  g918: {type: gain, k: 1.0001}
  g919: {type: gain, k: 1.0001}
  g920: {type: gain, k: 1.0001}
  g921: {type: gain, k: 1.0001}
  g922: {type: gain, k: 1.0001}
  g923: {type: gain, k: 1.0001}
  g924: {type: gain, k: 1.0001}
  g925: {type: gain, k: 1.0001}
  g926: {type: gain, k: 1.0001}
  g927: {type: gain, k: 1.0001}
  g928: {type: gain, k: 1.0001}
  g929: {type: gain, k: 1.0001}
  g930: {type: gain, k: 1.0001}
  g931: {type: gain, k: 1.0001}
  g932: {type: gain, k: 1.0001}
  g933: {type: gain, k: 1.0001}
  g934: {type: gain, k: 1.0001}
  g935: {type: gain, k: 1.0001}
  g936: {type: gain, k: 1.0001}
  g937: {type: gain, k: 1.0001}
  g938: {type: gain, k: 1.0001}
  g939: {type: gain, k: 1.0001}
  g940: {type: gain, k: 1.0001}
  g941: {type: gain, k: 1.0001}
  g942: {type: gain, k: 1.0001}
  g943: {type: gain, k: 1.0001}
  g944: {type: gain, k: 1.0001}
  g945: {type: gain, k: 1.0001}
  g946: {type: gain, k: 1.0001}
  g947: {type: gain, k: 1.0001}
  g948: {type: gain, k: 1.0001}
  g949: {type: gain, k: 1.0001}
  g950: {type: gain, k: 1.0001}
  g951: {type: gain, k: 1.0001}
  g952: {type: gain, k: 1.0001}
  g953: {type: gain, k: 1.0001}
  g954: {type: gain, k: 1.0001}
  g955: {type: gain, k: 1.0001}
  g956: {type: gain, k: 1.0001}
  g957: {type: gain, k: 1.0001}
  g958: {type: gain, k: 1.0001}
  g959: {type: gain, k: 1.0001}
  g960: {type: gain, k: 1.0001}
  g961: {type: gain, k: 1.0001}
  g962: {type: gain, k: 1.0001}
  g963: {type: gain, k: 1.0001}
  g964: {type: gain, k: 1.0001}
  g965: {type: gain, k: 1.0001}
  g966: {type: gain, k: 1.0001}
  g967: {type: gain, k: 1.0001}
  g968: {type: gain, k: 1.0001}
  g969: {type: gain, k: 1.0001}
  g970: {type: gain, k: 1.0001}
  g971: {type: gain, k: 1.0001}
  g972: {type: gain, k: 1.0001}
  g973: {type: gain, k: 1.0001}
  g974: {type: gain, k: 1.0001}
  g975: {type: gain, k: 1.0001}
  g976: {type: gain, k: 1.0001}
  g977: {type: gain, k: 1.0001}
  g978: {type: gain, k: 1.0001}
  g979: {type: gain, k: 1.0001}
  g980: {type: gain, k: 1.0001}
  g981: {type: gain, k: 1.0001}
  g982: {type: gain, k: 1.0001}
  g983: {type: gain, k: 1.0001}
  g984: {type: gain, k: 1.0001}
  g985: {type: gain, k: 1.0001}
  g986: {type: gain, k: 1.0001}
  g987: {type: gain, k: 1.0001}
  g988: {type: gain, k: 1.0001}
  g989: {type: gain, k: 1.0001}
  g990: {type: gain, k: 1.0001}
  g991: {type: gain, k: 1.0001}
  g992: {type: gain, k: 1.0001}
  g993: {type: gain, k: 1.0001}
  g994: {type: gain, k: 1.0001}
  g995: {type: gain, k: 1.0001}
  g996: {type: gain, k: 1.0001}
  g997: {type: gain, k: 1.0001}
  g998: {type: gain, k: 1.0001}
  g999: {type: gain, k: 1.0001}
  g1000: {type: gain, k: 1.0001}
  g1001: {type: gain, k: 1.0001}
  g1002: {type: gain, k: 1.0001}
  g1003: {type: gain, k: 1.0001}
  g1004: {type: gain, k: 1.0001}
  g1005: {type: gain, k: 1.0001}
  g1006: {type: gain, k: 1.0001}
  g1007: {type: gain, k: 1.0001}
  g1008: {type: gain, k: 1.0001}
  g1009: {type: gain, k: 1.0001}
  g1010: {type: gain, k: 1.0001}
  g1011: {type: gain, k: 1.0001}
  g1012: {type: gain, k: 1.0001}
  g1013: {type: gain, k: 1.0001}
  g1014: {type: gain, k: 1.0001}
  g1015: {type: gain, k: 1.0001}
  g1016: {type: gain, k: 1.0001}
  g1017: {type: gain, k: 1.0001}
  g1018: {type: gain, k: 1.0001}
  g1019: {type: gain, k: 1.0001}
  g1020: {type: gain, k: 1.0001}
  g1021: {type: gain, k: 1.0001}
  g1022: {type: gain, k: 1.0001}
  g1023: {type: gain, k: 1.0001}
  g1024: {type: gain, k: 1.0001}
  g1025: {type: gain, k: 1.0001}
  g1026: {type: gain, k: 1.0001}
  g1027: {type: gain, k: 1.0001}
  g1028: {type: gain, k: 1.0001}
  g1029: {type: gain, k: 1.0001}
  g1030: {type: gain, k: 1.0001}
  g1031: {type: gain, k: 1.0001}
  g1032: {type: gain, k: 1.0001}
  g1033: {type: gain, k: 1.0001}
  g1034: {type: gain, k: 1.0001}
  g1035: {type: gain, k: 1.0001}
  g1036: {type: gain, k: 1.0001}
  g1037: {type: gain, k: 1.0001}
  g1038: {type: gain, k: 1.0001}
  g1039: {type: gain, k: 1.0001}
  g1040: {type: gain, k: 1.0001}
  g1041: {type: gain, k: 1.0001}
  g1042: {type: gain, k: 1.0001}
  g1043: {type: gain, k: 1.0001}
  g1044: {type: gain, k: 1.0001}
  g1045: {type: gain, k: 1.0001}
  g1046: {type: gain, k: 1.0001}
  g1047: {type: gain, k: 1.0001}
  g1048: {type: gain, k: 1.0001}
  g1049: {type: gain, k: 1.0001}
  g1050: {type: gain, k: 1.0001}
  g1051: {type: gain, k: 1.0001}
  g1052: {type: gain, k: 1.0001}
  g1053: {type: gain, k: 1.0001}
  g1054: {type: gain, k: 1.0001}
  g1055: {type: gain, k: 1.0001}
  g1056: {type: gain, k: 1.0001}
  g1057: {type: gain, k: 1.0001}
  g1058: {type: gain, k: 1.0001}
  g1059: {type: gain, k: 1.0001}
  g1060: {type: gain, k: 1.0001}
  g1061: {type: gain, k: 1.0001}
  g1062: {type: gain, k: 1.0001}
  g1063: {type: gain, k: 1.0001}
  g1064: {type: gain, k: 1.0001}
  g1065: {type: gain, k: 1.0001}
  g1066: {type: gain, k: 1.0001}
  g1067: {type: gain, k: 1.0001}
  g1068: {type: gain, k: 1.0001}
  g1069: {type: gain, k: 1.0001}
  g1070: {type: gain, k: 1.0001}
  g1071: {type: gain, k: 1.0001}
  g1072: {type: gain, k: 1.0001}
  g1073: {type: gain, k: 1.0001}
  g1074: {type: gain, k: 1.0001}
  g1075: {type: gain, k: 1.0001}
  g1076: {type: gain, k: 1.0001}
  g1077: {type: gain, k: 1.0001}
  g1078: {type: gain, k: 1.0001}
  g1079: {type: gain, k: 1.0001}
  g1080: {type: gain, k: 1.0001}
  g1081: {type: gain, k: 1.0001}
  g1082: {type: gain, k: 1.0001}
  g1083: {type: gain, k: 1.0001}
  g1084: {type: gain, k: 1.0001}
  g1085: {type: gain, k: 1.0001}
  g1086: {type: gain, k: 1.0001}
  g1087: {type: gain, k: 1.0001}
  g1088: {type: gain, k: 1.0001}
  g1089: {type: gain, k: 1.0001}
  g1090: {type: gain, k: 1.0001}
  g1091: {type: gain, k: 1.0001}
  g1092: {type: gain, k: 1.0001}
  g1093: {type: gain, k: 1.0001}
  g1094: {type: gain, k: 1.0001}
  g1095: {type: gain, k: 1.0001}
  g1096: {type: gain, k: 1.0001}
  g1097: {type: gain, k: 1.0001}
  g1098: {type: gain, k: 1.0001}
  g1099: {type: gain, k: 1.0001}
  g1100: {type: gain, k: 1.0001}
  g1101: {type: gain, k: 1.0001}
  g1102: {type: gain, k: 1.0001}
  g1103: {type: gain, k: 1.0001}
  g1104: {type: gain, k: 1.0001}
  g1105: {type: gain, k: 1.0001}
  g1106: {type: gain, k: 1.0001}
  g1107: {type: gain, k: 1.0001}
  g1108: {type: gain, k: 1.0001}
  g1109: {type: gain, k: 1.0001}
  g1110: {type: gain, k: 1.0001}
  g1111: {type: gain, k: 1.0001}
  g1112: {type: gain, k: 1.0001}
  g1113: {type: gain, k: 1.0001}
  g1114: {type: gain, k: 1.0001}
  g1115: {type: gain, k: 1.0001}
  g1116: {type: gain, k: 1.0001}
  g1117: {type: gain, k: 1.0001}
  g1118: {type: gain, k: 1.0001}
  g1119: {type: gain, k: 1.0001}
  g1120: {type: gain, k: 1.0001}
  g1121: {type: gain, k: 1.0001}
  g1122: {type: gain, k: 1.0001}
  g1123: {type: gain, k: 1.0001}
  g1124: {type: gain, k: 1.0001}
  g1125: {type: gain, k: 1.0001}
  g1126: {type: gain, k: 1.0001}
  g1127: {type: gain, k: 1.0001}
  g1128: {type: gain, k: 1.0001}
  g1129: {type: gain, k: 1.0001}
  g1130: {type: gain, k: 1.0001}
  g1131: {type: gain, k: 1.0001}
  g1132: {type: gain, k: 1.0001}
  g1133: {type: gain, k: 1.0001}
  g1134: {type: gain, k: 1.0001}
  g1135: {type: gain, k: 1.0001}
  g1136: {type: gain, k: 1.0001}
  g1137: {type: gain, k: 1.0001}
  g1138: {type: gain, k: 1.0001}
  g1139: {type: gain, k: 1.0001}
  g1140: {type: gain, k: 1.0001}
  g1141: {type: gain, k: 1.0001}
  g1142: {type: gain, k: 1.0001}
  g1143: {type: gain, k: 1.0001}
  g1144: {type: gain, k: 1.0001}
  g1145: {type: gain, k: 1.0001}
  g1146: {type: gain, k: 1.0001}
  g1147: {type: gain, k: 1.0001}
  g1148: {type: gain, k: 1.0001}
  g1149: {type: gain, k: 1.0001}
  g1150: {type: gain, k: 1.0001}
  g1151: {type: gain, k: 1.0001}
  g1152: {type: gain, k: 1.0001}
  g1153: {type: gain, k: 1.0001}
  g1154: {type: gain, k: 1.0001}
  g1155: {type: gain, k: 1.0001}
  g1156: {type: gain, k: 1.0001}
  g1157: {type: gain, k: 1.0001}
  g1158: {type: gain, k: 1.0001}
  g1159: {type: gain, k: 1.0001}
  g1160: {type: gain, k: 1.0001}
  g1161: {type: gain, k: 1.0001}
  g1162: {type: gain, k: 1.0001}
  g1163: {type: gain, k: 1.0001}
  g1164: {type: gain, k: 1.0001}
  g1165: {type: gain, k: 1.0001}
  g1166: {type: gain, k: 1.0001}
  g1167: {type: gain, k: 1.0001}
  g1168: {type: gain, k: 1.0001}
  g1169: {type: gain, k: 1.0001}
  g1170: {type: gain, k: 1.0001}
  g1171: {type: gain, k: 1.0001}
  g1172: {type: gain, k: 1.0001}
  g1173: {type: gain, k: 1.0001}
  g1174: {type: gain, k: 1.0001}
  g1175: {type: gain, k: 1.0001}
  g1176: {type: gain, k: 1.0001}
  g1177: {type: gain, k: 1.0001}
  g1178: {type: gain, k: 1.0001}
  g1179: {type: gain, k: 1.0001}
  g1180: {type: gain, k: 1.0001}
  g1181: {type: gain, k: 1.0001}
  g1182: {type: gain, k: 1.0001}
  g1183: {type: gain, k: 1.0001}
  g1184: {type: gain, k: 1.0001}
  g1185: {type: gain, k: 1.0001}
  g1186: {type: gain, k: 1.0001}
  g1187: {type: gain, k: 1.0001}
  g1188: {type: gain, k: 1.0001}
  g1189: {type: gain, k: 1.0001}
  g1190: {type: gain, k: 1.0001}
  g1191: {type: gain, k: 1.0001}
  g1192: {type: gain, k: 1.0001}
  g1193: {type: gain, k: 1.0001}
  g1194: {type: gain, k: 1.0001}
  g1195: {type: gain, k: 1.0001}
  g1196: {type: gain, k: 1.0001}
  g1197: {type: gain, k: 1.0001}
  g1198: {type: gain, k: 1.0001}
  g1199: {type: gain, k: 1.0001}
  g1200: {type: gain, k: 1.0001}
  g1201: {type: gain, k: 1.0001}
  g1202: {type: gain, k: 1.0001}
  g1203: {type: gain, k: 1.0001}
  g1204: {type: gain, k: 1.0001}
  g1205: {type: gain, k: 1.0001}
  g1206: {type: gain, k: 1.0001}
  g1207: {type: gain, k: 1.0001}
  g1208: {type: gain, k: 1.0001}
  g1209: {type: gain, k: 1.0001}
  g1210: {type: gain, k: 1.0001}
  g1211: {type: gain, k: 1.0001}
  g1212: {type: gain, k: 1.0001}
  g1213: {type: gain, k: 1.0001}
  g1214: {type: gain, k: 1.0001}
  g1215: {type: gain, k: 1.0001}
  g1216: {type: gain, k: 1.0001}
  g1217: {type: gain, k: 1.0001}
  g1218: {type: gain, k: 1.0001}
  g1219: {type: gain, k: 1.0001}
  g1220: {type: gain, k: 1.0001}
  g1221: {type: gain, k: 1.0001}
  g1222: {type: gain, k: 1.0001}
  g1223: {type: gain, k: 1.0001}
  g1224: {type: gain, k: 1.0001}
  g1225: {type: gain, k: 1.0001}
  g1226: {type: gain, k: 1.0001}
  g1227: {type: gain, k: 1.0001}
  g1228: {type: gain, k: 1.0001}
  g1229: {type: gain, k: 1.0001}
  g1230: {type: gain, k: 1.0001}
  g1231: {type: gain, k: 1.0001}
  g1232: {type: gain, k: 1.0001}
  g1233: {type: gain, k: 1.0001}
  g1234: {type: gain, k: 1.0001}
  g1235: {type: gain, k: 1.0001}
  g1236: {type: gain, k: 1.0001}
  g1237: {type: gain, k: 1.0001}
  g1238: {type: gain, k: 1.0001}
  g1239: {type: gain, k: 1.0001}
  g1240: {type: gain, k: 1.0001}
  g1241: {type: gain, k: 1.0001}
  g1242: {type: gain, k: 1.0001}
  g1243: {type: gain, k: 1.0001}
  g1244: {type: gain, k: 1.0001}
  g1245: {type: gain, k: 1.0001}
  g1246: {type: gain, k: 1.0001}
  g1247: {type: gain, k: 1.0001}
  g1248: {type: gain, k: 1.0001}
  g1249: {type: gain, k: 1.0001}
  g1250: {type: gain, k: 1.0001}
  g1251: {type: gain, k: 1.0001}
  g1252: {type: gain, k: 1.0001}
  g1253: {type: gain, k: 1.0001}
  g1254: {type: gain, k: 1.0001}
  g1255: {type: gain, k: 1.0001}
  g1256: {type: gain, k: 1.0001}
  g1257: {type: gain, k: 1.0001}
  g1258: {type: gain, k: 1.0001}
  g1259: {type: gain, k: 1.0001}
  g1260: {type: gain, k: 1.0001}
  g1261: {type: gain, k: 1.0001}
  g1262: {type: gain, k: 1.0001}
  g1263: {type: gain, k: 1.0001}
  g1264: {type: gain, k: 1.0001}
  g1265: {type: gain, k: 1.0001}
  g1266: {type: gain, k: 1.0001}
  g1267: {type: gain, k: 1.0001}
  g1268: {type: gain, k: 1.0001}
  g1269: {type: gain, k: 1.0001}
  g1270: {type: gain, k: 1.0001}
  g1271: {type: gain, k: 1.0001}
  g1272: {type: gain, k: 1.0001}
  g1273: {type: gain, k: 1.0001}
  g1274: {type: gain, k: 1.0001}
  g1275: {type: gain, k: 1.0001}
  g1276: {type: gain, k: 1.0001}
  g1277: {type: gain, k: 1.0001}
  g1278: {type: gain, k: 1.0001}
  g1279: {type: gain, k: 1.0001}
  g1280: {type: gain, k: 1.0001}
  g1281: {type: gain, k: 1.0001}
  g1282: {type: gain, k: 1.0001}
  g1283: {type: gain, k: 1.0001}
  g1284: {type: gain, k: 1.0001}
  g1285: {type: gain, k: 1.0001}
  g1286: {type: gain, k: 1.0001}
  g1287: {type: gain, k: 1.0001}
  g1288: {type: gain, k: 1.0001}
  g1289: {type: gain, k: 1.0001}
  g1290: {type: gain, k: 1.0001}
  g1291: {type: gain, k: 1.0001}
  g1292: {type: gain, k: 1.0001}
  g1293: {type: gain, k: 1.0001}
  g1294: {type: gain, k: 1.0001}
  g1295: {type: gain, k: 1.0001}
  g1296: {type: gain, k: 1.0001}
  g1297: {type: gain, k: 1.0001}
  g1298: {type: gain, k: 1.0001}
  g1299: {type: gain, k: 1.0001}
  g1300: {type: gain, k: 1.0001}
  g1301: {type: gain, k: 1.0001}
  g1302: {type: gain, k: 1.0001}
  g1303: {type: gain, k: 1.0001}
  g1304: {type: gain, k: 1.0001}
  g1305: {type: gain, k: 1.0001}
  g1306: {type: gain, k: 1.0001}
  g1307: {type: gain, k: 1.0001}
  g1308: {type: gain, k: 1.0001}
  g1309: {type: gain, k: 1.0001}
  g1310: {type: gain, k: 1.0001}
  g1311: {type: gain, k: 1.0001}
  g1312: {type: gain, k: 1.0001}
  g1313: {type: gain, k: 1.0001}
  g1314: {type: gain, k: 1.0001}
  g1315: {type: gain, k: 1.0001}
  g1316: {type: gain, k: 1.0001}
  g1317: {type: gain, k: 1.0001}
  g1318: {type: gain, k: 1.0001}
  g1319: {type: gain, k: 1.0001}
  g1320: {type: gain, k: 1.0001}
  g1321: {type: gain, k: 1.0001}
  g1322: {type: gain, k: 1.0001}
  g1323: {type: gain, k: 1.0001}
  g1324: {type: gain, k: 1.0001}
  g1325: {type: gain, k: 1.0001}
  g1326: {type: gain, k: 1.0001}
  g1327: {type: gain, k: 1.0001}
  g1328: {type: gain, k: 1.0001}
  g1329: {type: gain, k: 1.0001}
  g1330: {type: gain, k: 1.0001}
  g1331: {type: gain, k: 1.0001}
  g1332: {type: gain, k: 1.0001}
  g1333: {type: gain, k: 1.0001}
  g1334: {type: gain, k: 1.0001}
  g1335: {type: gain, k: 1.0001}
  g1336: {type: gain, k: 1.0001}
  g1337: {type: gain, k: 1.0001}
  g1338: {type: gain, k: 1.0001}
  g1339: {type: gain, k: 1.0001}
  g1340: {type: gain, k: 1.0001}
  g1341: {type: gain, k: 1.0001}
  g1342: {type: gain, k: 1.0001}
  g1343: {type: gain, k: 1.0001}
  g1344: {type: gain, k: 1.0001}
  g1345: {type: gain, k: 1.0001}
  g1346: {type: gain, k: 1.0001}
  g1347: {type: gain, k: 1.0001}
  g1348: {type: gain, k: 1.0001}
  g1349: {type: gain, k: 1.0001}
  g1350: {type: gain, k: 1.0001}
  g1351: {type: gain, k: 1.0001}
  g1352: {type: gain, k: 1.0001}
  g1353: {type: gain, k: 1.0001}
  g1354: {type: gain, k: 1.0001}
  g1355: {type: gain, k: 1.0001}
  g1356: {type: gain, k: 1.0001}
  g1357: {type: gain, k: 1.0001}
  g1358: {type: gain, k: 1.0001}
  g1359: {type: gain, k: 1.0001}
  g1360: {type: gain, k: 1.0001}
  g1361: {type: gain, k: 1.0001}
  g1362: {type: gain, k: 1.0001}
  g1363: {type: gain, k: 1.0001}
  g1364: {type: gain, k: 1.0001}
  g1365: {type: gain, k: 1.0001}
  g1366: {type: gain, k: 1.0001}
  g1367: {type: gain, k: 1.0001}
  g1368: {type: gain, k: 1.0001}
  g1369: {type: gain, k: 1.0001}
  g1370: {type: gain, k: 1.0001}
  g1371: {type: gain, k: 1.0001}
  g1372: {type: gain, k: 1.0001}
  g1373: {type: gain, k: 1.0001}
  g1374: {type: gain, k: 1.0001}
  g1375: {type: gain, k: 1.0001}
  g1376: {type: gain, k: 1.0001}
  g1377: {type: gain, k: 1.0001}
  g1378: {type: gain, k: 1.0001}
  g1379: {type: gain, k: 1.0001}
  g1380: {type: gain, k: 1.0001}
  g1381: {type: gain, k: 1.0001}
  g1382: {type: gain, k: 1.0001}
  g1383: {type: gain, k: 1.0001}
  g1384: {type: gain, k: 1.0001}
  g1385: {type: gain, k: 1.0001}
  g1386: {type: gain, k: 1.0001}
  g1387: {type: gain, k: 1.0001}
  g1388: {type: gain, k: 1.0001}
  g1389: {type: gain, k: 1.0001}
  g1390: {type: gain, k: 1.0001}
  g1391: {type: gain, k: 1.0001}
  g1392: {type: gain, k: 1.0001}
  g1393: {type: gain, k: 1.0001}
  g1394: {type: gain, k: 1.0001}
  g1395: {type: gain, k: 1.0001}
  g1396: {type: gain, k: 1.0001}
  g1397: {type: gain, k: 1.0001}
  g1398: {type: gain, k: 1.0001}
  g1399: {type: gain, k: 1.0001}
  g1400: {type: gain, k: 1.0001}
  g1401: {type: gain, k: 1.0001}
  g1402: {type: gain, k: 1.0001}
  g1403: {type: gain, k: 1.0001}
  g1404: {type: gain, k: 1.0001}
  g1405: {type: gain, k: 1.0001}
  g1406: {type: gain, k: 1.0001}
  g1407: {type: gain, k: 1.0001}
  g1408: {type: gain, k: 1.0001}
  g1409: {type: gain, k: 1.0001}
  g1410: {type: gain, k: 1.0001}
  g1411: {type: gain, k: 1.0001}
  g1412: {type: gain, k: 1.0001}
  g1413: {type: gain, k: 1.0001}
  g1414: {type: gain, k: 1.0001}
  g1415: {type: gain, k: 1.0001}
  g1416: {type: gain, k: 1.0001}
  g1417: {type: gain, k: 1.0001}
  g1418: {type: gain, k: 1.0001}
  g1419: {type: gain, k: 1.0001}
  g1420: {type: gain, k: 1.0001}
  g1421: {type: gain, k: 1.0001}
  g1422: {type: gain, k: 1.0001}
  g1423: {type: gain, k: 1.0001}
  g1424: {type: gain, k: 1.0001}
  g1425: {type: gain, k: 1.0001}
  g1426: {type: gain, k: 1.0001}
  g1427: {type: gain, k: 1.0001}
  g1428: {type: gain, k: 1.0001}
  g1429: {type: gain, k: 1.0001}
  g1430: {type: gain, k: 1.0001}
  g1431: {type: gain, k: 1.0001}
  g1432: {type: gain, k: 1.0001}
  g1433: {type: gain, k: 1.0001}
  g1434: {type: gain, k: 1.0001}
  g1435: {type: gain, k: 1.0001}
  g1436: {type: gain, k: 1.0001}
  g1437: {type: gain, k: 1.0001}
  g1438: {type: gain, k: 1.0001}
  g1439: {type: gain, k: 1.0001}
  g1440: {type: gain, k: 1.0001}
  g1441: {type: gain, k: 1.0001}
  g1442: {type: gain, k: 1.0001}
  g1443: {type: gain, k: 1.0001}
  g1444: {type: gain, k: 1.0001}
  g1445: {type: gain, k: 1.0001}
  g1446: {type: gain, k: 1.0001}
  g1447: {type: gain, k: 1.0001}
  g1448: {type: gain, k: 1.0001}
  g1449: {type: gain, k: 1.0001}
  g1450: {type: gain, k: 1.0001}
  g1451: {type: gain, k: 1.0001}
  g1452: {type: gain, k: 1.0001}
  g1453: {type: gain, k: 1.0001}
  g1454: {type: gain, k: 1.0001}
  g1455: {type: gain, k: 1.0001}
  g1456: {type: gain, k: 1.0001}
  g1457: {type: gain, k: 1.0001}
  g1458: {type: gain, k: 1.0001}
  g1459: {type: gain, k: 1.0001}
  g1460: {type: gain, k: 1.0001}
  g1461: {type: gain, k: 1.0001}
  g1462: {type: gain, k: 1.0001}
  g1463: {type: gain, k: 1.0001}
  g1464: {type: gain, k: 1.0001}
  g1465: {type: gain, k: 1.0001}
  g1466: {type: gain, k: 1.0001}
  g1467: {type: gain, k: 1.0001}
  g1468: {type: gain, k: 1.0001}
  g1469: {type: gain, k: 1.0001}
  g1470: {type: gain, k: 1.0001}
  g1471: {type: gain, k: 1.0001}
  g1472: {type: gain, k: 1.0001}
  g1473: {type: gain, k: 1.0001}
  g1474: {type: gain, k: 1.0001}
  g1475: {type: gain, k: 1.0001}
  g1476: {type: gain, k: 1.0001}
  g1477: {type: gain, k: 1.0001}
  g1478: {type: gain, k: 1.0001}
  g1479: {type: gain, k: 1.0001}
  g1480: {type: gain, k: 1.0001}
  g1481: {type: gain, k: 1.0001}
  g1482: {type: gain, k: 1.0001}
  g1483: {type: gain, k: 1.0001}
  g1484: {type: gain, k: 1.0001}
  g1485: {type: gain, k: 1.0001}
  g1486: {type: gain, k: 1.0001}
  g1487: {type: gain, k: 1.0001}
  g1488: {type: gain, k: 1.0001}
  g1489: {type: gain, k: 1.0001}
  g1490: {type: gain, k: 1.0001}
  g1491: {type: gain, k: 1.0001}
  g1492: {type: gain, k: 1.0001}
  g1493: {type: gain, k: 1.0001}
  g1494: {type: gain, k: 1.0001}
  g1495: {type: gain, k: 1.0001}
  g1496: {type: gain, k: 1.0001}
  g1497: {type: gain, k: 1.0001}
  g1498: {type: gain, k: 1.0001}
  g1499: {type: gain, k: 1.0001}
  g1500: {type: gain, k: 1.0001}
  g1501: {type: gain, k: 1.0001}
  g1502: {type: gain, k: 1.0001}
  g1503: {type: gain, k: 1.0001}
  g1504: {type: gain, k: 1.0001}
  g1505: {type: gain, k: 1.0001}
  g1506: {type: gain, k: 1.0001}
  g1507: {type: gain, k: 1.0001}
  g1508: {type: gain, k: 1.0001}
  g1509: {type: gain, k: 1.0001}
  g1510: {type: gain, k: 1.0001}
  g1511: {type: gain, k: 1.0001}
  g1512: {type: gain, k: 1.0001}
  g1513: {type: gain, k: 1.0001}
  g1514: {type: gain, k: 1.0001}
  g1515: {type: gain, k: 1.0001}
  g1516: {type: gain, k: 1.0001}
  g1517: {type: gain, k: 1.0001}
  g1518: {type: gain, k: 1.0001}
  g1519: {type: gain, k: 1.0001}
  g1520: {type: gain, k: 1.0001}
  g1521: {type: gain, k: 1.0001}
  g1522: {type: gain, k: 1.0001}
  g1523: {type: gain, k: 1.0001}
  g1524: {type: gain, k: 1.0001}
  g1525: {type: gain, k: 1.0001}
  g1526: {type: gain, k: 1.0001}
  g1527: {type: gain, k: 1.0001}
  g1528: {type: gain, k: 1.0001}
  g1529: {type: gain, k: 1.0001}
  g1530: {type: gain, k: 1.0001}
  g1531: {type: gain, k: 1.0001}
  g1532: {type: gain, k: 1.0001}
  g1533: {type: gain, k: 1.0001}
  g1534: {type: gain, k: 1.0001}
  g1535: {type: gain, k: 1.0001}
  g1536: {type: gain, k: 1.0001}
  g1537: {type: gain, k: 1.0001}
  g1538: {type: gain, k: 1.0001}
  g1539: {type: gain, k: 1.0001}
  g1540: {type: gain, k: 1.0001}
  g1541: {type: gain, k: 1.0001}
  g1542: {type: gain, k: 1.0001}
  g1543: {type: gain, k: 1.0001}
  g1544: {type: gain, k: 1.0001}
  g1545: {type: gain, k: 1.0001}
  g1546: {type: gain, k: 1.0001}
  g1547: {type: gain, k: 1.0001}
  g1548: {type: gain, k: 1.0001}
  g1549: {type: gain, k: 1.0001}
  g1550: {type: gain, k: 1.0001}
  g1551: {type: gain, k: 1.0001}
  g1552: {type: gain, k: 1.0001}
  g1553: {type: gain, k: 1.0001}
  g1554: {type: gain, k: 1.0001}
  g1555: {type: gain, k: 1.0001}
  g1556: {type: gain, k: 1.0001}
  g1557: {type: gain, k: 1.0001}
  g1558: {type: gain, k: 1.0001}
  g1559: {type: gain, k: 1.0001}
  g1560: {type: gain, k: 1.0001}
  g1561: {type: gain, k: 1.0001}
  g1562: {type: gain, k: 1.0001}
  g1563: {type: gain, k: 1.0001}
  g1564: {type: gain, k: 1.0001}
  g1565: {type: gain, k: 1.0001}
  g1566: {type: gain, k: 1.0001}
  g1567: {type: gain, k: 1.0001}
  g1568: {type: gain, k: 1.0001}
  g1569: {type: gain, k: 1.0001}
  g1570: {type: gain, k: 1.0001}
  g1571: {type: gain, k: 1.0001}
  g1572: {type: gain, k: 1.0001}
  g1573: {type: gain, k: 1.0001}
  g1574: {type: gain, k: 1.0001}
  g1575: {type: gain, k: 1.0001}
  g1576: {type: gain, k: 1.0001}
  g1577: {type: gain, k: 1.0001}
  g1578: {type: gain, k: 1.0001}
  g1579: {type: gain, k: 1.0001}
  g1580: {type: gain, k: 1.0001}
  g1581: {type: gain, k: 1.0001}
  g1582: {type: gain, k: 1.0001}
  g1583: {type: gain, k: 1.0001}
  g1584: {type: gain, k: 1.0001}
  g1585: {type: gain, k: 1.0001}
  g1586: {type: gain, k: 1.0001}
  g1587: {type: gain, k: 1.0001}
  g1588: {type: gain, k: 1.0001}
  g1589: {type: gain, k: 1.0001}
  g1590: {type: gain, k: 1.0001}
  g1591: {type: gain, k: 1.0001}
  g1592: {type: gain, k: 1.0001}
  g1593: {type: gain, k: 1.0001}
  g1594: {type: gain, k: 1.0001}
  g1595: {type: gain, k: 1.0001}
  g1596: {type: gain, k: 1.0001}
  g1597: {type: gain, k: 1.0001}
  g1598: {type: gain, k: 1.0001}
  g1599: {type: gain, k: 1.0001}
  g1600: {type: gain, k: 1.0001}
  g1601: {type: gain, k: 1.0001}
  g1602: {type: gain, k: 1.0001}
  g1603: {type: gain, k: 1.0001}
  g1604: {type: gain, k: 1.0001}
  g1605: {type: gain, k: 1.0001}
  g1606: {type: gain, k: 1.0001}
  g1607: {type: gain, k: 1.0001}
  g1608: {type: gain, k: 1.0001}
  g1609: {type: gain, k: 1.0001}
  g1610: {type: gain, k: 1.0001}
  g1611: {type: gain, k: 1.0001}
  g1612: {type: gain, k: 1.0001}
  g1613: {type: gain, k: 1.0001}
  g1614: {type: gain, k: 1.0001}
  g1615: {type: gain, k: 1.0001}
  g1616: {type: gain, k: 1.0001}
  g1617: {type: gain, k: 1.0001}
  g1618: {type: gain, k: 1.0001}
  g1619: {type: gain, k: 1.0001}
  g1620: {type: gain, k: 1.0001}
  g1621: {type: gain, k: 1.0001}
  g1622: {type: gain, k: 1.0001}
  g1623: {type: gain, k: 1.0001}
  g1624: {type: gain, k: 1.0001}
  g1625: {type: gain, k: 1.0001}
  g1626: {type: gain, k: 1.0001}
  g1627: {type: gain, k: 1.0001}
  g1628: {type: gain, k: 1.0001}
  g1629: {type: gain, k: 1.0001}
  g1630: {type: gain, k: 1.0001}
  g1631: {type: gain, k: 1.0001}
  g1632: {type: gain, k: 1.0001}
  g1633: {type: gain, k: 1.0001}
  g1634: {type: gain, k: 1.0001}
  g1635: {type: gain, k: 1.0001}
  g1636: {type: gain, k: 1.0001}
  g1637: {type: gain, k: 1.0001}
  g1638: {type: gain, k: 1.0001}
  g1639: {type: gain, k: 1.0001}
  g1640: {type: gain, k: 1.0001}
  g1641: {type: gain, k: 1.0001}
  g1642: {type: gain, k: 1.0001}
  g1643: {type: gain, k: 1.0001}
  g1644: {type: gain, k: 1.0001}
  g1645: {type: gain, k: 1.0001}
  g1646: {type: gain, k: 1.0001}
  g1647: {type: gain, k: 1.0001}
  g1648: {type: gain, k: 1.0001}
  g1649: {type: gain, k: 1.0001}
  g1650: {type: gain, k: 1.0001}
  g1651: {type: gain, k: 1.0001}
  g1652: {type: gain, k: 1.0001}
  g1653: {type: gain, k: 1.0001}
  g1654: {type: gain, k: 1.0001}
  g1655: {type: gain, k: 1.0001}
  g1656: {type: gain, k: 1.0001}
  g1657: {type: gain, k: 1.0001}
  g1658: {type: gain, k: 1.0001}
  g1659: {type: gain, k: 1.0001}
  g1660: {type: gain, k: 1.0001}
  g1661: {type: gain, k: 1.0001}
  g1662: {type: gain, k: 1.0001}
  g1663: {type: gain, k: 1.0001}
  g1664: {type: gain, k: 1.0001}
  g1665: {type: gain, k: 1.0001}
  g1666: {type: gain, k: 1.0001}
  g1667: {type: gain, k: 1.0001}
  g1668: {type: gain, k: 1.0001}
  g1669: {type: gain, k: 1.0001}
  g1670: {type: gain, k: 1.0001}
  g1671: {type: gain, k: 1.0001}
  g1672: {type: gain, k: 1.0001}
  g1673: {type: gain, k: 1.0001}
  g1674: {type: gain, k: 1.0001}
  g1675: {type: gain, k: 1.0001}
  g1676: {type: gain, k: 1.0001}
  g1677: {type: gain, k: 1.0001}
  g1678: {type: gain, k: 1.0001}
  g1679: {type: gain, k: 1.0001}
  g1680: {type: gain, k: 1.0001}
  g1681: {type: gain, k: 1.0001}
  g1682: {type: gain, k: 1.0001}
  g1683: {type: gain, k: 1.0001}
  g1684: {type: gain, k: 1.0001}
  g1685: {type: gain, k: 1.0001}
  g1686: {type: gain, k: 1.0001}
  g1687: {type: gain, k: 1.0001}
  g1688: {type: gain, k: 1.0001}
  g1689: {type: gain, k: 1.0001}
  g1690: {type: gain, k: 1.0001}
  g1691: {type: gain, k: 1.0001}
  g1692: {type: gain, k: 1.0001}
  g1693: {type: gain, k: 1.0001}
  g1694: {type: gain, k: 1.0001}
  g1695: {type: gain, k: 1.0001}
  g1696: {type: gain, k: 1.0001}
  g1697: {type: gain, k: 1.0001}
  g1698: {type: gain, k: 1.0001}
  g1699: {type: gain, k: 1.0001}
  g1700: {type: gain, k: 1.0001}
  g1701: {type: gain, k: 1.0001}
  g1702: {type: gain, k: 1.0001}
  g1703: {type: gain, k: 1.0001}
  g1704: {type: gain, k: 1.0001}
  g1705: {type: gain, k: 1.0001}
  g1706: {type: gain, k: 1.0001}
  g1707: {type: gain, k: 1.0001}
  g1708: {type: gain, k: 1.0001}
  g1709: {type: gain, k: 1.0001}
  g1710: {type: gain, k: 1.0001}
  g1711: {type: gain, k: 1.0001}
  g1712: {type: gain, k: 1.0001}
  g1713: {type: gain, k: 1.0001}
  g1714: {type: gain, k: 1.0001}
  g1715: {type: gain, k: 1.0001}
  g1716: {type: gain, k: 1.0001}
  g1717: {type: gain, k: 1.0001}
  g1718: {type: gain, k: 1.0001}
  g1719: {type: gain, k: 1.0001}
  g1720: {type: gain, k: 1.0001}
  g1721: {type: gain, k: 1.0001}
  g1722: {type: gain, k: 1.0001}
  g1723: {type: gain, k: 1.0001}
  g1724: {type: gain, k: 1.0001}
  g1725: {type: gain, k: 1.0001}
  g1726: {type: gain, k: 1.0001}
  g1727: {type: gain, k: 1.0001}
  g1728: {type: gain, k: 1.0001}
  g1729: {type: gain, k: 1.0001}
  g1730: {type: gain, k: 1.0001}
  g1731: {type: gain, k: 1.0001}
  g1732: {type: gain, k: 1.0001}
  g1733: {type: gain, k: 1.0001}
  g1734: {type: gain, k: 1.0001}
  g1735: {type: gain, k: 1.0001}
  g1736: {type: gain, k: 1.0001}
  g1737: {type: gain, k: 1.0001}
  g1738: {type: gain, k: 1.0001}
  g1739: {type: gain, k: 1.0001}
  g1740: {type: gain, k: 1.0001}
  g1741: {type: gain, k: 1.0001}
  g1742: {type: gain, k: 1.0001}
  g1743: {type: gain, k: 1.0001}
  g1744: {type: gain, k: 1.0001}
  g1745: {type: gain, k: 1.0001}
  g1746: {type: gain, k: 1.0001}
  g1747: {type: gain, k: 1.0001}
  g1748: {type: gain, k: 1.0001}
  g1749: {type: gain, k: 1.0001}
  g1750: {type: gain, k: 1.0001}
  g1751: {type: gain, k: 1.0001}
  g1752: {type: gain, k: 1.0001}
  g1753: {type: gain, k: 1.0001}
  g1754: {type: gain, k: 1.0001}
  g1755: {type: gain, k: 1.0001}
  g1756: {type: gain, k: 1.0001}
  g1757: {type: gain, k: 1.0001}
  g1758: {type: gain, k: 1.0001}
  g1759: {type: gain, k: 1.0001}
  g1760: {type: gain, k: 1.0001}
  g1761: {type: gain, k: 1.0001}
  g1762: {type: gain, k: 1.0001}
  g1763: {type: gain, k: 1.0001}
  g1764: {type: gain, k: 1.0001}
  g1765: {type: gain, k: 1.0001}
  g1766: {type: gain, k: 1.0001}
  g1767: {type: gain, k: 1.0001}
  g1768: {type: gain, k: 1.0001}
  g1769: {type: gain, k: 1.0001}
  g1770: {type: gain, k: 1.0001}
  g1771: {type: gain, k: 1.0001}
  g1772: {type: gain, k: 1.0001}
  g1773: {type: gain, k: 1.0001}
  g1774: {type: gain, k: 1.0001}
  g1775: {type: gain, k: 1.0001}
  g1776: {type: gain, k: 1.0001}
  g1777: {type: gain, k: 1.0001}
  g1778: {type: gain, k: 1.0001}
  g1779: {type: gain, k: 1.0001}
  g1780: {type: gain, k: 1.0001}
  g1781: {type: gain, k: 1.0001}
  g1782: {type: gain, k: 1.0001}
  g1783: {type: gain, k: 1.0001}
  g1784: {type: gain, k: 1.0001}
  g1785: {type: gain, k: 1.0001}
  g1786: {type: gain, k: 1.0001}
  g1787: {type: gain, k: 1.0001}
  g1788: {type: gain, k: 1.0001}
  g1789: {type: gain, k: 1.0001}
  g1790: {type: gain, k: 1.0001}
  g1791: {type: gain, k: 1.0001}
  g1792: {type: gain, k: 1.0001}
  g1793: {type: gain, k: 1.0001}
  g1794: {type: gain, k: 1.0001}
  g1795: {type: gain, k: 1.0001}
  g1796: {type: gain, k: 1.0001}
  g1797: {type: gain, k: 1.0001}
  g1798: {type: gain, k: 1.0001}
  g1799: {type: gain, k: 1.0001}
  g1800: {type: gain, k: 1.0001}
  g1801: {type: gain, k: 1.0001}
  g1802: {type: gain, k: 1.0001}
  g1803: {type: gain, k: 1.0001}
  g1804: {type: gain, k: 1.0001}
  g1805: {type: gain, k: 1.0001}
  g1806: {type: gain, k: 1.0001}
  g1807: {type: gain, k: 1.0001}
  g1808: {type: gain, k: 1.0001}
  g1809: {type: gain, k: 1.0001}
  g1810: {type: gain, k: 1.0001}
  g1811: {type: gain, k: 1.0001}
  g1812: {type: gain, k: 1.0001}
  g1813: {type: gain, k: 1.0001}
  g1814: {type: gain, k: 1.0001}
  g1815: {type: gain, k: 1.0001}
  g1816: {type: gain, k: 1.0001}
  g1817: {type: gain, k: 1.0001}
  g1818: {type: gain, k: 1.0001}
  g1819: {type: gain, k: 1.0001}
  g1820: {type: gain, k: 1.0001}
  g1821: {type: gain, k: 1.0001}
  g1822: {type: gain, k: 1.0001}
  g1823: {type: gain, k: 1.0001}
  g1824: {type: gain, k: 1.0001}
  g1825: {type: gain, k: 1.0001}
  g1826: {type: gain, k: 1.0001}
  g1827: {type: gain, k: 1.0001}
  g1828: {type: gain, k: 1.0001}
  g1829: {type: gain, k: 1.0001}
  g1830: {type: gain, k: 1.0001}
  g1831: {type: gain, k: 1.0001}
  g1832: {type: gain, k: 1.0001}
  g1833: {type: gain, k: 1.0001}
  g1834: {type: gain, k: 1.0001}
  g1835: {type: gain, k: 1.0001}
  g1836: {type: gain, k: 1.0001}
  g1837: {type: gain, k: 1.0001}
  g1838: {type: gain, k: 1.0001}
  g1839: {type: gain, k: 1.0001}
  g1840: {type: gain, k: 1.0001}
  g1841: {type: gain, k: 1.0001}
  g1842: {type: gain, k: 1.0001}
  g1843: {type: gain, k: 1.0001}
  g1844: {type: gain, k: 1.0001}
  g1845: {type: gain, k: 1.0001}
  g1846: {type: gain, k: 1.0001}
  g1847: {type: gain, k: 1.0001}
  g1848: {type: gain, k: 1.0001}
  g1849: {type: gain, k: 1.0001}
  g1850: {type: gain, k: 1.0001}
  g1851: {type: gain, k: 1.0001}
  g1852: {type: gain, k: 1.0001}
  g1853: {type: gain, k: 1.0001}
  g1854: {type: gain, k: 1.0001}
  g1855: {type: gain, k: 1.0001}
  g1856: {type: gain, k: 1.0001}
  g1857: {type: gain, k: 1.0001}
  g1858: {type: gain, k: 1.0001}
  g1859: {type: gain, k: 1.0001}
  g1860: {type: gain, k: 1.0001}
  g1861: {type: gain, k: 1.0001}
  g1862: {type: gain, k: 1.0001}
  g1863: {type: gain, k: 1.0001}
  g1864: {type: gain, k: 1.0001}
  g1865: {type: gain, k: 1.0001}
  g1866: {type: gain, k: 1.0001}
  g1867: {type: gain, k: 1.0001}
  g1868: {type: gain, k: 1.0001}
  g1869: {type: gain, k: 1.0001}
  g1870: {type: gain, k: 1.0001}
  g1871: {type: gain, k: 1.0001}
  g1872: {type: gain, k: 1.0001}
  g1873: {type: gain, k: 1.0001}
  g1874: {type: gain, k: 1.0001}
  g1875: {type: gain, k: 1.0001}
  g1876: {type: gain, k: 1.0001}
  g1877: {type: gain, k: 1.0001}
  g1878: {type: gain, k: 1.0001}
  g1879: {type: gain, k: 1.0001}
  g1880: {type: gain, k: 1.0001}
  g1881: {type: gain, k: 1.0001}
  g1882: {type: gain, k: 1.0001}
  g1883: {type: gain, k: 1.0001}
  g1884: {type: gain, k: 1.0001}
  g1885: {type: gain, k: 1.0001}
  g1886: {type: gain, k: 1.0001}
  g1887: {type: gain, k: 1.0001}
  g1888: {type: gain, k: 1.0001}
  g1889: {type: gain, k: 1.0001}
  g1890: {type: gain, k: 1.0001}
  g1891: {type: gain, k: 1.0001}
  g1892: {type: gain, k: 1.0001}
  g1893: {type: gain, k: 1.0001}
  g1894: {type: gain, k: 1.0001}
  g1895: {type: gain, k: 1.0001}
  g1896: {type: gain, k: 1.0001}
  g1897: {type: gain, k: 1.0001}
  g1898: {type: gain, k: 1.0001}
  g1899: {type: gain, k: 1.0001}
  g1900: {type: gain, k: 1.0001}
  g1901: {type: gain, k: 1.0001}
  g1902: {type: gain, k: 1.0001}
  g1903: {type: gain, k: 1.0001}
  g1904: {type: gain, k: 1.0001}
  g1905: {type: gain, k: 1.0001}
  g1906: {type: gain, k: 1.0001}
  g1907: {type: gain, k: 1.0001}
  g1908: {type: gain, k: 1.0001}
  g1909: {type: gain, k: 1.0001}
  g1910: {type: gain, k: 1.0001}
  g1911: {type: gain, k: 1.0001}
  g1912: {type: gain, k: 1.0001}
  g1913: {type: gain, k: 1.0001}
  g1914: {type: gain, k: 1.0001}
  g1915: {type: gain, k: 1.0001}
  g1916: {type: gain, k: 1.0001}
  g1917: {type: gain, k: 1.0001}
  g1918: {type: gain, k: 1.0001}
  g1919: {type: gain, k: 1.0001}
  g1920: {type: gain, k: 1.0001}
  g1921: {type: gain, k: 1.0001}
  g1922: {type: gain, k: 1.0001}
  g1923: {type: gain, k: 1.0001}
  g1924: {type: gain, k: 1.0001}
  g1925: {type: gain, k: 1.0001}
  g1926: {type: gain, k: 1.0001}
  g1927: {type: gain, k: 1.0001}
  g1928: {type: gain, k: 1.0001}
  g1929: {type: gain, k: 1.0001}
  g1930: {type: gain, k: 1.0001}
  g1931: {type: gain, k: 1.0001}
  g1932: {type: gain, k: 1.0001}
  g1933: {type: gain, k: 1.0001}
  g1934: {type: gain, k: 1.0001}
  g1935: {type: gain, k: 1.0001}
  g1936: {type: gain, k: 1.0001}
  g1937: {type: gain, k: 1.0001}
  g1938: {type: gain, k: 1.0001}
  g1939: {type: gain, k: 1.0001}
  g1940: {type: gain, k: 1.0001}
  g1941: {type: gain, k: 1.0001}
  g1942: {type: gain, k: 1.0001}
  g1943: {type: gain, k: 1.0001}
  g1944: {type: gain, k: 1.0001}
  g1945: {type: gain, k: 1.0001}
  g1946: {type: gain, k: 1.0001}
  g1947: {type: gain, k: 1.0001}
  g1948: {type: gain, k: 1.0001}
  g1949: {type: gain, k: 1.0001}
  g1950: {type: gain, k: 1.0001}
  g1951: {type: gain, k: 1.0001}
  g1952: {type: gain, k: 1.0001}
  g1953: {type: gain, k: 1.0001}
  g1954: {type: gain, k: 1.0001}
  g1955: {type: gain, k: 1.0001}
  g1956: {type: gain, k: 1.0001}
  g1957: {type: gain, k: 1.0001}
  g1958: {type: gain, k: 1.0001}
  g1959: {type: gain, k: 1.0001}
  g1960: {type: gain, k: 1.0001}
  g1961: {type: gain, k: 1.0001}
  g1962: {type: gain, k: 1.0001}
  g1963: {type: gain, k: 1.0001}
  g1964: {type: gain, k: 1.0001}
  g1965: {type: gain, k: 1.0001}
  g1966: {type: gain, k: 1.0001}
  g1967: {type: gain, k: 1.0001}
  g1968: {type: gain, k: 1.0001}
  g1969: {type: gain, k: 1.0001}
  g1970: {type: gain, k: 1.0001}
  g1971: {type: gain, k: 1.0001}
  g1972: {type: gain, k: 1.0001}
  g1973: {type: gain, k: 1.0001}
  g1974: {type: gain, k: 1.0001}
  g1975: {type: gain, k: 1.0001}
  g1976: {type: gain, k: 1.0001}
  g1977: {type: gain, k: 1.0001}
  g1978: {type: gain, k: 1.0001}
  g1979: {type: gain, k: 1.0001}
  g1980: {type: gain, k: 1.0001}
  g1981: {type: gain, k: 1.0001}
  g1982: {type: gain, k: 1.0001}
  g1983: {type: gain, k: 1.0001}
  g1984: {type: gain, k: 1.0001}
  g1985: {type: gain, k: 1.0001}
  g1986: {type: gain, k: 1.0001}
  g1987: {type: gain, k: 1.0001}
  g1988: {type: gain, k: 1.0001}
  g1989: {type: gain, k: 1.0001}
  g1990: {type: gain, k: 1.0001}
  g1991: {type: gain, k: 1.0001}
  g1992: {type: gain, k: 1.0001}
  g1993: {type: gain, k: 1.0001}
  g1994: {type: gain, k: 1.0001}
  g1995: {type: gain, k: 1.0001}
  g1996: {type: gain, k: 1.0001}
  g1997: {type: gain, k: 1.0001}
  g1998: {type: gain, k: 1.0001}
  g1999: {type: gain, k: 1.0001}
  g2000: {type: gain, k: 1.0001}
  g2001: {type: gain, k: 1.0001}
  g2002: {type: gain, k: 1.0001}
  g2003: {type: gain, k: 1.0001}
  g2004: {type: gain, k: 1.0001}
  g2005: {type: gain, k: 1.0001}
  g2006: {type: gain, k: 1.0001}
  g2007: {type: gain, k: 1.0001}
  g2008: {type: gain, k: 1.0001}
  g2009: {type: gain, k: 1.0001}
  g2010: {type: gain, k: 1.0001}
  g2011: {type: gain, k: 1.0001}
  g2012: {type: gain, k: 1.0001}
  g2013: {type: gain, k: 1.0001}
  g2014: {type: gain, k: 1.0001}
  g2015: {type: gain, k: 1.0001}
  g2016: {type: gain, k: 1.0001}
  g2017: {type: gain, k: 1.0001}
  g2018: {type: gain, k: 1.0001}
  g2019: {type: gain, k: 1.0001}
  g2020: {type: gain, k: 1.0001}
  g2021: {type: gain, k: 1.0001}
  g2022: {type: gain, k: 1.0001}
  g2023: {type: gain, k: 1.0001}
  g2024: {type: gain, k: 1.0001}
  g2025: {type: gain, k: 1.0001}
  g2026: {type: gain, k: 1.0001}
  g2027: {type: gain, k: 1.0001}
  g2028: {type: gain, k: 1.0001}
  g2029: {type: gain, k: 1.0001}
  g2030: {type: gain, k: 1.0001}
  g2031: {type: gain, k: 1.0001}
  g2032: {type: gain, k: 1.0001}
  g2033: {type: gain, k: 1.0001}
  g2034: {type: gain, k: 1.0001}
  g2035: {type: gain, k: 1.0001}
  g2036: {type: gain, k: 1.0001}
  g2037: {type: gain, k: 1.0001}
  g2038: {type: gain, k: 1.0001}
  g2039: {type: gain, k: 1.0001}
  g2040: {type: gain, k: 1.0001}
  g2041: {type: gain, k: 1.0001}
  g2042: {type: gain, k: 1.0001}
  g2043: {type: gain, k: 1.0001}
  g2044: {type: gain, k: 1.0001}
  g2045: {type: gain, k: 1.0001}
  g2046: {type: gain, k: 1.0001}
  g2047: {type: gain, k: 1.0001}
  g2048: {type: gain, k: 1.0001}
  g2049: {type: gain, k: 1.0001}
  g2050: {type: gain, k: 1.0001}
  g2051: {type: gain, k: 1.0001}
  g2052: {type: gain, k: 1.0001}
  g2053: {type: gain, k: 1.0001}
  g2054: {type: gain, k: 1.0001}
  g2055: {type: gain, k: 1.0001}
  g2056: {type: gain, k: 1.0001}
  g2057: {type: gain, k: 1.0001}
  g2058: {type: gain, k: 1.0001}
  g2059: {type: gain, k: 1.0001}
  g2060: {type: gain, k: 1.0001}
  g2061: {type: gain, k: 1.0001}
  g2062: {type: gain, k: 1.0001}
  g2063: {type: gain, k: 1.0001}
  g2064: {type: gain, k: 1.0001}
  g2065: {type: gain, k: 1.0001}
  g2066: {type: gain, k: 1.0001}
  g2067: {type: gain, k: 1.0001}
  g2068: {type: gain, k: 1.0001}
  g2069: {type: gain, k: 1.0001}
  g2070: {type: gain, k: 1.0001}
  g2071: {type: gain, k: 1.0001}
  g2072: {type: gain, k: 1.0001}
  g2073: {type: gain, k: 1.0001}
  g2074: {type: gain, k: 1.0001}
  g2075: {type: gain, k: 1.0001}
  g2076: {type: gain, k: 1.0001}
  g2077: {type: gain, k: 1.0001}
  g2078: {type: gain, k: 1.0001}
  g2079: {type: gain, k: 1.0001}
  g2080: {type: gain, k: 1.0001}
  g2081: {type: gain, k: 1.0001}
  g2082: {type: gain, k: 1.0001}
  g2083: {type: gain, k: 1.0001}
  g2084: {type: gain, k: 1.0001}
  g2085: {type: gain, k: 1.0001}
  g2086: {type: gain, k: 1.0001}
  g2087: {type: gain, k: 1.0001}
  g2088: {type: gain, k: 1.0001}
  g2089: {type: gain, k: 1.0001}
  g2090: {type: gain, k: 1.0001}
  g2091: {type: gain, k: 1.0001}
  g2092: {type: gain, k: 1.0001}
  g2093: {type: gain, k: 1.0001}
  g2094: {type: gain, k: 1.0001}
  g2095: {type: gain, k: 1.0001}
  g2096: {type: gain, k: 1.0001}
  g2097: {type: gain, k: 1.0001}
  g2098: {type: gain, k: 1.0001}
  g2099: {type: gain, k: 1.0001}
  g2100: {type: gain, k: 1.0001}
  g2101: {type: gain, k: 1.0001}
  g2102: {type: gain, k: 1.0001}
  g2103: {type: gain, k: 1.0001}
  g2104: {type: gain, k: 1.0001}
  g2105: {type: gain, k: 1.0001}
  g2106: {type: gain, k: 1.0001}
  g2107: {type: gain, k: 1.0001}
  g2108: {type: gain, k: 1.0001}
  g2109: {type: gain, k: 1.0001}
  g2110: {type: gain, k: 1.0001}
  g2111: {type: gain, k: 1.0001}
  g2112: {type: gain, k: 1.0001}
  g2113: {type: gain, k: 1.0001}
  g2114: {type: gain, k: 1.0001}
  g2115: {type: gain, k: 1.0001}
  g2116: {type: gain, k: 1.0001}
  g2117: {type: gain, k: 1.0001}
  g2118: {type: gain, k: 1.0001}
  g2119: {type: gain, k: 1.0001}
  g2120: {type: gain, k: 1.0001}
  g2121: {type: gain, k: 1.0001}
  g2122: {type: gain, k: 1.0001}
  g2123: {type: gain, k: 1.0001}
  g2124: {type: gain, k: 1.0001}
  g2125: {type: gain, k: 1.0001}
  g2126: {type: gain, k: 1.0001}
  g2127: {type: gain, k: 1.0001}
  g2128: {type: gain, k: 1.0001}
  g2129: {type: gain, k: 1.0001}
  g2130: {type: gain, k: 1.0001}
  g2131: {type: gain, k: 1.0001}
  g2132: {type: gain, k: 1.0001}
  g2133: {type: gain, k: 1.0001}
  g2134: {type: gain, k: 1.0001}
  g2135: {type: gain, k: 1.0001}
  g2136: {type: gain, k: 1.0001}
  g2137: {type: gain, k: 1.0001}
  g2138: {type: gain, k: 1.0001}
  g2139: {type: gain, k: 1.0001}
  g2140: {type: gain, k: 1.0001}
  g2141: {type: gain, k: 1.0001}
  g2142: {type: gain, k: 1.0001}
  g2143: {type: gain, k: 1.0001}
  g2144: {type: gain, k: 1.0001}
  g2145: {type: gain, k: 1.0001}
  g2146: {type: gain, k: 1.0001}
  g2147: {type: gain, k: 1.0001}
  g2148: {type: gain, k: 1.0001}
  g2149: {type: gain, k: 1.0001}
  g2150: {type: gain, k: 1.0001}
  g2151: {type: gain, k: 1.0001}
  g2152: {type: gain, k: 1.0001}
  g2153: {type: gain, k: 1.0001}
  g2154: {type: gain, k: 1.0001}
  g2155: {type: gain, k: 1.0001}
  g2156: {type: gain, k: 1.0001}
  g2157: {type: gain, k: 1.0001}
  g2158: {type: gain, k: 1.0001}
  g2159: {type: gain, k: 1.0001}
  g2160: {type: gain, k: 1.0001}
  g2161: {type: gain, k: 1.0001}
  g2162: {type: gain, k: 1.0001}
  g2163: {type: gain, k: 1.0001}
  g2164: {type: gain, k: 1.0001}
  g2165: {type: gain, k: 1.0001}
  g2166: {type: gain, k: 1.0001}
  g2167: {type: gain, k: 1.0001}
  g2168: {type: gain, k: 1.0001}
  g2169: {type: gain, k: 1.0001}
  g2170: {type: gain, k: 1.0001}
  g2171: {type: gain, k: 1.0001}
  g2172: {type: gain, k: 1.0001}
  g2173: {type: gain, k: 1.0001}
  g2174: {type: gain, k: 1.0001}
  g2175: {type: gain, k: 1.0001}
  g2176: {type: gain, k: 1.0001}
  g2177: {type: gain, k: 1.0001}
  g2178: {type: gain, k: 1.0001}
  g2179: {type: gain, k: 1.0001}
  g2180: {type: gain, k: 1.0001}
  g2181: {type: gain, k: 1.0001}
  g2182: {type: gain, k: 1.0001}
  g2183: {type: gain, k: 1.0001}
  g2184: {type: gain, k: 1.0001}
  g2185: {type: gain, k: 1.0001}
  g2186: {type: gain, k: 1.0001}
  g2187: {type: gain, k: 1.0001}
  g2188: {type: gain, k: 1.0001}
  g2189: {type: gain, k: 1.0001}
  g2190: {type: gain, k: 1.0001}
  g2191: {type: gain, k: 1.0001}
  g2192: {type: gain, k: 1.0001}
  g2193: {type: gain, k: 1.0001}
  g2194: {type: gain, k: 1.0001}
  g2195: {type: gain, k: 1.0001}
  g2196: {type: gain, k: 1.0001}
  g2197: {type: gain, k: 1.0001}
  g2198: {type: gain, k: 1.0001}
  g2199: {type: gain, k: 1.0001}
  g2200: {type: gain, k: 1.0001}
  g2201: {type: gain, k: 1.0001}
  g2202: {type: gain, k: 1.0001}
  g2203: {type: gain, k: 1.0001}
  g2204: {type: gain, k: 1.0001}
  g2205: {type: gain, k: 1.0001}
  g2206: {type: gain, k: 1.0001}
  g2207: {type: gain, k: 1.0001}
  g2208: {type: gain, k: 1.0001}
  g2209: {type: gain, k: 1.0001}
  g2210: {type: gain, k: 1.0001}
  g2211: {type: gain, k: 1.0001}
  g2212: {type: gain, k: 1.0001}
  g2213: {type: gain, k: 1.0001}
  g2214: {type: gain, k: 1.0001}
  g2215: {type: gain, k: 1.0001}
  g2216: {type: gain, k: 1.0001}
  g2217: {type: gain, k: 1.0001}
  g2218: {type: gain, k: 1.0001}
  g2219: {type: gain, k: 1.0001}
  g2220: {type: gain, k: 1.0001}
  g2221: {type: gain, k: 1.0001}
  g2222: {type: gain, k: 1.0001}
  g2223: {type: gain, k: 1.0001}
  g2224: {type: gain, k: 1.0001}
  g2225: {type: gain, k: 1.0001}
  g2226: {type: gain, k: 1.0001}
  g2227: {type: gain, k: 1.0001}
  g2228: {type: gain, k: 1.0001}
  g2229: {type: gain, k: 1.0001}
  g2230: {type: gain, k: 1.0001}
  g2231: {type: gain, k: 1.0001}
  g2232: {type: gain, k: 1.0001}
  g2233: {type: gain, k: 1.0001}
  g2234: {type: gain, k: 1.0001}
  g2235: {type: gain, k: 1.0001}
  g2236: {type: gain, k: 1.0001}
  g2237: {type: gain, k: 1.0001}
  g2238: {type: gain, k: 1.0001}
  g2239: {type: gain, k: 1.0001}
  g2240: {type: gain, k: 1.0001}
  g2241: {type: gain, k: 1.0001}
  g2242: {type: gain, k: 1.0001}
  g2243: {type: gain, k: 1.0001}
  g2244: {type: gain, k: 1.0001}
  g2245: {type: gain, k: 1.0001}
  g2246: {type: gain, k: 1.0001}
  g2247: {type: gain, k: 1.0001}
  g2248: {type: gain, k: 1.0001}
  g2249: {type: gain, k: 1.0001}
  g2250: {type: gain, k: 1.0001}
  g2251: {type: gain, k: 1.0001}
  g2252: {type: gain, k: 1.0001}
  g2253: {type: gain, k: 1.0001}
  g2254: {type: gain, k: 1.0001}
  g2255: {type: gain, k: 1.0001}
  g2256: {type: gain, k: 1.0001}
  g2257: {type: gain, k: 1.0001}
  g2258: {type: gain, k: 1.0001}
  g2259: {type: gain, k: 1.0001}
  g2260: {type: gain, k: 1.0001}
  g2261: {type: gain, k: 1.0001}
  g2262: {type: gain, k: 1.0001}
  g2263: {type: gain, k: 1.0001}
  g2264: {type: gain, k: 1.0001}
  g2265: {type: gain, k: 1.0001}
  g2266: {type: gain, k: 1.0001}
  g2267: {type: gain, k: 1.0001}
  g2268: {type: gain, k: 1.0001}
  g2269: {type: gain, k: 1.0001}
  g2270: {type: gain, k: 1.0001}
  g2271: {type: gain, k: 1.0001}
  g2272: {type: gain, k: 1.0001}
  g2273: {type: gain, k: 1.0001}
  g2274: {type: gain, k: 1.0001}
  g2275: {type: gain, k: 1.0001}
  g2276: {type: gain, k: 1.0001}
  g2277: {type: gain, k: 1.0001}
  g2278: {type: gain, k: 1.0001}
  g2279: {type: gain, k: 1.0001}
  g2280: {type: gain, k: 1.0001}
  g2281: {type: gain, k: 1.0001}
  g2282: {type: gain, k: 1.0001}
  g2283: {type: gain, k: 1.0001}
  g2284: {type: gain, k: 1.0001}
  g2285: {type: gain, k: 1.0001}
  g2286: {type: gain, k: 1.0001}
  g2287: {type: gain, k: 1.0001}
  g2288: {type: gain, k: 1.0001}
  g2289: {type: gain, k: 1.0001}
  g2290: {type: gain, k: 1.0001}
  g2291: {type: gain, k: 1.0001}
  g2292: {type: gain, k: 1.0001}
  g2293: {type: gain, k: 1.0001}
  g2294: {type: gain, k: 1.0001}
  g2295: {type: gain, k: 1.0001}
  g2296: {type: gain, k: 1.0001}
  g2297: {type: gain, k: 1.0001}
  g2298: {type: gain, k: 1.0001}
  g2299: {type: gain, k: 1.0001}
  g2300: {type: gain, k: 1.0001}
  g2301: {type: gain, k: 1.0001}
  g2302: {type: gain, k: 1.0001}
  g2303: {type: gain, k: 1.0001}
  g2304: {type: gain, k: 1.0001}
  g2305: {type: gain, k: 1.0001}
  g2306: {type: gain, k: 1.0001}
  g2307: {type: gain, k: 1.0001}
  g2308: {type: gain, k: 1.0001}
  g2309: {type: gain, k: 1.0001}
  g2310: {type: gain, k: 1.0001}
  g2311: {type: gain, k: 1.0001}
  g2312: {type: gain, k: 1.0001}
  g2313: {type: gain, k: 1.0001}
  g2314: {type: gain, k: 1.0001}
  g2315: {type: gain, k: 1.0001}
  g2316: {type: gain, k: 1.0001}
  g2317: {type: gain, k: 1.0001}
  g2318: {type: gain, k: 1.0001}
  g2319: {type: gain, k: 1.0001}
  g2320: {type: gain, k: 1.0001}
  g2321: {type: gain, k: 1.0001}
  g2322: {type: gain, k: 1.0001}
  g2323: {type: gain, k: 1.0001}
  g2324: {type: gain, k: 1.0001}
  g2325: {type: gain, k: 1.0001}
  g2326: {type: gain, k: 1.0001}
  g2327: {type: gain, k: 1.0001}
  g2328: {type: gain, k: 1.0001}
  g2329: {type: gain, k: 1.0001}
  g2330: {type: gain, k: 1.0001}
  g2331: {type: gain, k: 1.0001}
  g2332: {type: gain, k: 1.0001}
  g2333: {type: gain, k: 1.0001}
  g2334: {type: gain, k: 1.0001}
  g2335: {type: gain, k: 1.0001}
  g2336: {type: gain, k: 1.0001}
  g2337: {type: gain, k: 1.0001}
  g2338: {type: gain, k: 1.0001}
  g2339: {type: gain, k: 1.0001}
  g2340: {type: gain, k: 1.0001}
  g2341: {type: gain, k: 1.0001}
  g2342: {type: gain, k: 1.0001}
  g2343: {type: gain, k: 1.0001}
  g2344: {type: gain, k: 1.0001}
  g2345: {type: gain, k: 1.0001}
  g2346: {type: gain, k: 1.0001}
  g2347: {type: gain, k: 1.0001}
  g2348: {type: gain, k: 1.0001}
  g2349: {type: gain, k: 1.0001}
  g2350: {type: gain, k: 1.0001}
  g2351: {type: gain, k: 1.0001}
  g2352: {type: gain, k: 1.0001}
  g2353: {type: gain, k: 1.0001}
  g2354: {type: gain, k: 1.0001}
  g2355: {type: gain, k: 1.0001}
  g2356: {type: gain, k: 1.0001}
  g2357: {type: gain, k: 1.0001}
  g2358: {type: gain, k: 1.0001}
  g2359: {type: gain, k: 1.0001}
  g2360: {type: gain, k: 1.0001}
  g2361: {type: gain, k: 1.0001}
  g2362: {type: gain, k: 1.0001}
  g2363: {type: gain, k: 1.0001}
  g2364: {type: gain, k: 1.0001}
  g2365: {type: gain, k: 1.0001}
  g2366: {type: gain, k: 1.0001}
  g2367: {type: gain, k: 1.0001}
  g2368: {type: gain, k: 1.0001}
  g2369: {type: gain, k: 1.0001}
  g2370: {type: gain, k: 1.0001}
  g2371: {type: gain, k: 1.0001}
  g2372: {type: gain, k: 1.0001}
  g2373: {type: gain, k: 1.0001}
  g2374: {type: gain, k: 1.0001}
  g2375: {type: gain, k: 1.0001}
  g2376: {type: gain, k: 1.0001}
  g2377: {type: gain, k: 1.0001}
  g2378: {type: gain, k: 1.0001}
  g2379: {type: gain, k: 1.0001}
  g2380: {type: gain, k: 1.0001}
  g2381: {type: gain, k: 1.0001}
  g2382: {type: gain, k: 1.0001}
  g2383: {type: gain, k: 1.0001}
  g2384: {type: gain, k: 1.0001}
  g2385: {type: gain, k: 1.0001}
  g2386: {type: gain, k: 1.0001}
  g2387: {type: gain, k: 1.0001}
  g2388: {type: gain, k: 1.0001}
  g2389: {type: gain, k: 1.0001}
  g2390: {type: gain, k: 1.0001}
  g2391: {type: gain, k: 1.0001}
  g2392: {type: gain, k: 1.0001}
  g2393: {type: gain, k: 1.0001}
  g2394: {type: gain, k: 1.0001}
  g2395: {type: gain, k: 1.0001}
  g2396: {type: gain, k: 1.0001}
  g2397: {type: gain, k: 1.0001}
  g2398: {type: gain, k: 1.0001}
  g2399: {type: gain, k: 1.0001}
  g2400: {type: gain, k: 1.0001}
  g2401: {type: gain, k: 1.0001}
  g2402: {type: gain, k: 1.0001}
  g2403: {type: gain, k: 1.0001}
  g2404: {type: gain, k: 1.0001}
  g2405: {type: gain, k: 1.0001}
  g2406: {type: gain, k: 1.0001}
  g2407: {type: gain, k: 1.0001}
  g2408: {type: gain, k: 1.0001}
  g2409: {type: gain, k: 1.0001}
  g2410: {type: gain, k: 1.0001}
  g2411: {type: gain, k: 1.0001}
  g2412: {type: gain, k: 1.0001}
  g2413: {type: gain, k: 1.0001}
  g2414: {type: gain, k: 1.0001}
  g2415: {type: gain, k: 1.0001}
  g2416: {type: gain, k: 1.0001}
  g2417: {type: gain, k: 1.0001}
  g2418: {type: gain, k: 1.0001}
  g2419: {type: gain, k: 1.0001}
  g2420: {type: gain, k: 1.0001}
  g2421: {type: gain, k: 1.0001}
  g2422: {type: gain, k: 1.0001}
  g2423: {type: gain, k: 1.0001}
  g2424: {type: gain, k: 1.0001}
  g2425: {type: gain, k: 1.0001}
  g2426: {type: gain, k: 1.0001}
  g2427: {type: gain, k: 1.0001}
  g2428: {type: gain, k: 1.0001}
  g2429: {type: gain, k: 1.0001}
  g2430: {type: gain, k: 1.0001}
  g2431: {type: gain, k: 1.0001}
  g2432: {type: gain, k: 1.0001}
  g2433: {type: gain, k: 1.0001}
  g2434: {type: gain, k: 1.0001}
  g2435: {type: gain, k: 1.0001}
  g2436: {type: gain, k: 1.0001}
  g2437: {type: gain, k: 1.0001}
  g2438: {type: gain, k: 1.0001}
  g2439: {type: gain, k: 1.0001}
  g2440: {type: gain, k: 1.0001}
  g2441: {type: gain, k: 1.0001}
  g2442: {type: gain, k: 1.0001}
  g2443: {type: gain, k: 1.0001}
  g2444: {type: gain, k: 1.0001}
  g2445: {type: gain, k: 1.0001}
  g2446: {type: gain, k: 1.0001}
  g2447: {type: gain, k: 1.0001}
  g2448: {type: gain, k: 1.0001}
  g2449: {type: gain, k: 1.0001}
  g2450: {type: gain, k: 1.0001}
  g2451: {type: gain, k: 1.0001}
  g2452: {type: gain, k: 1.0001}
  g2453: {type: gain, k: 1.0001}
  g2454: {type: gain, k: 1.0001}
  g2455: {type: gain, k: 1.0001}
  g2456: {type: gain, k: 1.0001}
  g2457: {type: gain, k: 1.0001}
  g2458: {type: gain, k: 1.0001}
  g2459: {type: gain, k: 1.0001}
  g2460: {type: gain, k: 1.0001}
  g2461: {type: gain, k: 1.0001}
  g2462: {type: gain, k: 1.0001}
  g2463: {type: gain, k: 1.0001}
  g2464: {type: gain, k: 1.0001}
  g2465: {type: gain, k: 1.0001}
  g2466: {type: gain, k: 1.0001}
  g2467: {type: gain, k: 1.0001}
  g2468: {type: gain, k: 1.0001}
  g2469: {type: gain, k: 1.0001}
  g2470: {type: gain, k: 1.0001}
  g2471: {type: gain, k: 1.0001}
  g2472: {type: gain, k: 1.0001}
  g2473: {type: gain, k: 1.0001}
  g2474: {type: gain, k: 1.0001}
  g2475: {type: gain, k: 1.0001}
  g2476: {type: gain, k: 1.0001}
  g2477: {type: gain, k: 1.0001}
  g2478: {type: gain, k: 1.0001}
  g2479: {type: gain, k: 1.0001}
  g2480: {type: gain, k: 1.0001}
  g2481: {type: gain, k: 1.0001}
  g2482: {type: gain, k: 1.0001}
  g2483: {type: gain, k: 1.0001}
  g2484: {type: gain, k: 1.0001}
  g2485: {type: gain, k: 1.0001}
  g2486: {type: gain, k: 1.0001}
  g2487: {type: gain, k: 1.0001}
  g2488: {type: gain, k: 1.0001}
  g2489: {type: gain, k: 1.0001}
  g2490: {type: gain, k: 1.0001}
  g2491: {type: gain, k: 1.0001}
  g2492: {type: gain, k: 1.0001}
  g2493: {type: gain, k: 1.0001}
  g2494: {type: gain, k: 1.0001}
  g2495: {type: gain, k: 1.0001}
  g2496: {type: gain, k: 1.0001}
  g2497: {type: gain, k: 1.0001}
  g2498: {type: gain, k: 1.0001}
  g2499: {type: gain, k: 1.0001}
  g2500: {type: gain, k: 1.0001}
  g2501: {type: gain, k: 1.0001}
  g2502: {type: gain, k: 1.0001}
  g2503: {type: gain, k: 1.0001}
  g2504: {type: gain, k: 1.0001}
  g2505: {type: gain, k: 1.0001}
  g2506: {type: gain, k: 1.0001}
  g2507: {type: gain, k: 1.0001}
  g2508: {type: gain, k: 1.0001}
  g2509: {type: gain, k: 1.0001}
  g2510: {type: gain, k: 1.0001}
  g2511: {type: gain, k: 1.0001}
  g2512: {type: gain, k: 1.0001}
  g2513: {type: gain, k: 1.0001}
  g2514: {type: gain, k: 1.0001}
  g2515: {type: gain, k: 1.0001}
  g2516: {type: gain, k: 1.0001}
  g2517: {type: gain, k: 1.0001}
  g2518: {type: gain, k: 1.0001}
  g2519: {type: gain, k: 1.0001}
  g2520: {type: gain, k: 1.0001}
  g2521: {type: gain, k: 1.0001}
  g2522: {type: gain, k: 1.0001}
  g2523: {type: gain, k: 1.0001}
  g2524: {type: gain, k: 1.0001}
  g2525: {type: gain, k: 1.0001}
  g2526: {type: gain, k: 1.0001}
  g2527: {type: gain, k: 1.0001}
  g2528: {type: gain, k: 1.0001}
  g2529: {type: gain, k: 1.0001}
  g2530: {type: gain, k: 1.0001}
  g2531: {type: gain, k: 1.0001}
  g2532: {type: gain, k: 1.0001}
  g2533: {type: gain, k: 1.0001}
  g2534: {type: gain, k: 1.0001}
  g2535: {type: gain, k: 1.0001}
  g2536: {type: gain, k: 1.0001}
  g2537: {type: gain, k: 1.0001}
  g2538: {type: gain, k: 1.0001}
  g2539: {type: gain, k: 1.0001}
  g2540: {type: gain, k: 1.0001}
  g2541: {type: gain, k: 1.0001}
  g2542: {type: gain, k: 1.0001}
  g2543: {type: gain, k: 1.0001}
  g2544: {type: gain, k: 1.0001}
  g2545: {type: gain, k: 1.0001}
  g2546: {type: gain, k: 1.0001}
  g2547: {type: gain, k: 1.0001}
  g2548: {type: gain, k: 1.0001}
  g2549: {type: gain, k: 1.0001}
  g2550: {type: gain, k: 1.0001}
  g2551: {type: gain, k: 1.0001}
  g2552: {type: gain, k: 1.0001}
  g2553: {type: gain, k: 1.0001}
  g2554: {type: gain, k: 1.0001}
  g2555: {type: gain, k: 1.0001}
  g2556: {type: gain, k: 1.0001}
  g2557: {type: gain, k: 1.0001}
  g2558: {type: gain, k: 1.0001}
  g2559: {type: gain, k: 1.0001}
  g2560: {type: gain, k: 1.0001}
  g2561: {type: gain, k: 1.0001}
  g2562: {type: gain, k: 1.0001}
  g2563: {type: gain, k: 1.0001}
  g2564: {type: gain, k: 1.0001}
  g2565: {type: gain, k: 1.0001}
  g2566: {type: gain, k: 1.0001}
  g2567: {type: gain, k: 1.0001}
  g2568: {type: gain, k: 1.0001}
  g2569: {type: gain, k: 1.0001}
  g2570: {type: gain, k: 1.0001}
  g2571: {type: gain, k: 1.0001}
  g2572: {type: gain, k: 1.0001}
  g2573: {type: gain, k: 1.0001}
  g2574: {type: gain, k: 1.0001}
  g2575: {type: gain, k: 1.0001}
  g2576: {type: gain, k: 1.0001}
  g2577: {type: gain, k: 1.0001}
  g2578: {type: gain, k: 1.0001}
  g2579: {type: gain, k: 1.0001}
  g2580: {type: gain, k: 1.0001}
  g2581: {type: gain, k: 1.0001}
  g2582: {type: gain, k: 1.0001}
  g2583: {type: gain, k: 1.0001}
  g2584: {type: gain, k: 1.0001}
  g2585: {type: gain, k: 1.0001}
  g2586: {type: gain, k: 1.0001}
  g2587: {type: gain, k: 1.0001}
  g2588: {type: gain, k: 1.0001}
  g2589: {type: gain, k: 1.0001}
  g2590: {type: gain, k: 1.0001}
  g2591: {type: gain, k: 1.0001}
  g2592: {type: gain, k: 1.0001}
  g2593: {type: gain, k: 1.0001}
  g2594: {type: gain, k: 1.0001}
  g2595: {type: gain, k: 1.0001}
  g2596: {type: gain, k: 1.0001}
  g2597: {type: gain, k: 1.0001}
  g2598: {type: gain, k: 1.0001}
  g2599: {type: gain, k: 1.0001}
  g2600: {type: gain, k: 1.0001}
  g2601: {type: gain, k: 1.0001}
  g2602: {type: gain, k: 1.0001}
  g2603: {type: gain, k: 1.0001}
  g2604: {type: gain, k: 1.0001}
  g2605: {type: gain, k: 1.0001}
  g2606: {type: gain, k: 1.0001}
  g2607: {type: gain, k: 1.0001}
  g2608: {type: gain, k: 1.0001}
  g2609: {type: gain, k: 1.0001}
  g2610: {type: gain, k: 1.0001}
  g2611: {type: gain, k: 1.0001}
  g2612: {type: gain, k: 1.0001}
  g2613: {type: gain, k: 1.0001}
  g2614: {type: gain, k: 1.0001}
  g2615: {type: gain, k: 1.0001}
  g2616: {type: gain, k: 1.0001}
  g2617: {type: gain, k: 1.0001}
  g2618: {type: gain, k: 1.0001}
  g2619: {type: gain, k: 1.0001}
  g2620: {type: gain, k: 1.0001}
  g2621: {type: gain, k: 1.0001}
  g2622: {type: gain, k: 1.0001}
  g2623: {type: gain, k: 1.0001}
  g2624: {type: gain, k: 1.0001}
  g2625: {type: gain, k: 1.0001}
  g2626: {type: gain, k: 1.0001}
  g2627: {type: gain, k: 1.0001}
  g2628: {type: gain, k: 1.0001}
  g2629: {type: gain, k: 1.0001}
  g2630: {type: gain, k: 1.0001}
  g2631: {type: gain, k: 1.0001}
  g2632: {type: gain, k: 1.0001}
  g2633: {type: gain, k: 1.0001}
  g2634: {type: gain, k: 1.0001}
  g2635: {type: gain, k: 1.0001}
  g2636: {type: gain, k: 1.0001}
  g2637: {type: gain, k: 1.0001}
  g2638: {type: gain, k: 1.0001}
  g2639: {type: gain, k: 1.0001}
  g2640: {type: gain, k: 1.0001}
  g2641: {type: gain, k: 1.0001}
  g2642: {type: gain, k: 1.0001}
  g2643: {type: gain, k: 1.0001}
  g2644: {type: gain, k: 1.0001}
  g2645: {type: gain, k: 1.0001}
  g2646: {type: gain, k: 1.0001}
  g2647: {type: gain, k: 1.0001}
  g2648: {type: gain, k: 1.0001}
  g2649: {type: gain, k: 1.0001}
  g2650: {type: gain, k: 1.0001}
  g2651: {type: gain, k: 1.0001}
  g2652: {type: gain, k: 1.0001}
  g2653: {type: gain, k: 1.0001}
  g2654: {type: gain, k: 1.0001}
  g2655: {type: gain, k: 1.0001}
  g2656: {type: gain, k: 1.0001}
  g2657: {type: gain, k: 1.0001}
  g2658: {type: gain, k: 1.0001}
  g2659: {type: gain, k: 1.0001}
  g2660: {type: gain, k: 1.0001}
  g2661: {type: gain, k: 1.0001}
  g2662: {type: gain, k: 1.0001}
  g2663: {type: gain, k: 1.0001}
  g2664: {type: gain, k: 1.0001}
  g2665: {type: gain, k: 1.0001}
  g2666: {type: gain, k: 1.0001}
  g2667: {type: gain, k: 1.0001}
  g2668: {type: gain, k: 1.0001}
  g2669: {type: gain, k: 1.0001}
  g2670: {type: gain, k: 1.0001}
  g2671: {type: gain, k: 1.0001}
  g2672: {type: gain, k: 1.0001}
  g2673: {type: gain, k: 1.0001}
  g2674: {type: gain, k: 1.0001}
  g2675: {type: gain, k: 1.0001}
  g2676: {type: gain, k: 1.0001}
  g2677: {type: gain, k: 1.0001}
  g2678: {type: gain, k: 1.0001}
  g2679: {type: gain, k: 1.0001}
  g2680: {type: gain, k: 1.0001}
  g2681: {type: gain, k: 1.0001}
  g2682: {type: gain, k: 1.0001}
  g2683: {type: gain, k: 1.0001}
  g2684: {type: gain, k: 1.0001}
  g2685: {type: gain, k: 1.0001}
  g2686: {type: gain, k: 1.0001}
  g2687: {type: gain, k: 1.0001}
  g2688: {type: gain, k: 1.0001}
  g2689: {type: gain, k: 1.0001}
  g2690: {type: gain, k: 1.0001}
  g2691: {type: gain, k: 1.0001}
  g2692: {type: gain, k: 1.0001}
  g2693: {type: gain, k: 1.0001}
  g2694: {type: gain, k: 1.0001}
  g2695: {type: gain, k: 1.0001}
  g2696: {type: gain, k: 1.0001}
  g2697: {type: gain, k: 1.0001}
  g2698: {type: gain, k: 1.0001}
  g2699: {type: gain, k: 1.0001}
  g2700: {type: gain, k: 1.0001}
  g2701: {type: gain, k: 1.0001}
  g2702: {type: gain, k: 1.0001}
  g2703: {type: gain, k: 1.0001}
  g2704: {type: gain, k: 1.0001}
  g2705: {type: gain, k: 1.0001}
  g2706: {type: gain, k: 1.0001}
  g2707: {type: gain, k: 1.0001}
  g2708: {type: gain, k: 1.0001}
  g2709: {type: gain, k: 1.0001}
  g2710: {type: gain, k: 1.0001}
  g2711: {type: gain, k: 1.0001}
  g2712: {type: gain, k: 1.0001}
  g2713: {type: gain, k: 1.0001}
  g2714: {type: gain, k: 1.0001}
  g2715: {type: gain, k: 1.0001}
  g2716: {type: gain, k: 1.0001}
  g2717: {type: gain, k: 1.0001}
  g2718: {type: gain, k: 1.0001}
  g2719: {type: gain, k: 1.0001}
  g2720: {type: gain, k: 1.0001}
  g2721: {type: gain, k: 1.0001}
  g2722: {type: gain, k: 1.0001}
  g2723: {type: gain, k: 1.0001}
  g2724: {type: gain, k: 1.0001}
  g2725: {type: gain, k: 1.0001}
  g2726: {type: gain, k: 1.0001}
  g2727: {type: gain, k: 1.0001}
  g2728: {type: gain, k: 1.0001}
  g2729: {type: gain, k: 1.0001}
  g2730: {type: gain, k: 1.0001}
  g2731: {type: gain, k: 1.0001}
  g2732: {type: gain, k: 1.0001}
  g2733: {type: gain, k: 1.0001}
  g2734: {type: gain, k: 1.0001}
  g2735: {type: gain, k: 1.0001}
  g2736: {type: gain, k: 1.0001}
  g2737: {type: gain, k: 1.0001}
  g2738: {type: gain, k: 1.0001}
  g2739: {type: gain, k: 1.0001}
  g2740: {type: gain, k: 1.0001}
  g2741: {type: gain, k: 1.0001}
  g2742: {type: gain, k: 1.0001}
  g2743: {type: gain, k: 1.0001}
  g2744: {type: gain, k: 1.0001}
  g2745: {type: gain, k: 1.0001}
  g2746: {type: gain, k: 1.0001}
  g2747: {type: gain, k: 1.0001}
  g2748: {type: gain, k: 1.0001}
  g2749: {type: gain, k: 1.0001}
  g2750: {type: gain, k: 1.0001}
  g2751: {type: gain, k: 1.0001}
  g2752: {type: gain, k: 1.0001}
  g2753: {type: gain, k: 1.0001}
  g2754: {type: gain, k: 1.0001}
  g2755: {type: gain, k: 1.0001}
  g2756: {type: gain, k: 1.0001}
  g2757: {type: gain, k: 1.0001}
  g2758: {type: gain, k: 1.0001}
  g2759: {type: gain, k: 1.0001}
  g2760: {type: gain, k: 1.0001}
  g2761: {type: gain, k: 1.0001}
  g2762: {type: gain, k: 1.0001}
  g2763: {type: gain, k: 1.0001}
  g2764: {type: gain, k: 1.0001}
  g2765: {type: gain, k: 1.0001}
  g2766: {type: gain, k: 1.0001}
  g2767: {type: gain, k: 1.0001}
  g2768: {type: gain, k: 1.0001}
  g2769: {type: gain, k: 1.0001}
  g2770: {type: gain, k: 1.0001}
  g2771: {type: gain, k: 1.0001}
  g2772: {type: gain, k: 1.0001}
  g2773: {type: gain, k: 1.0001}
  g2774: {type: gain, k: 1.0001}
  g2775: {type: gain, k: 1.0001}
  g2776: {type: gain, k: 1.0001}
  g2777: {type: gain, k: 1.0001}
  g2778: {type: gain, k: 1.0001}
  g2779: {type: gain, k: 1.0001}
  g2780: {type: gain, k: 1.0001}
  g2781: {type: gain, k: 1.0001}
  g2782: {type: gain, k: 1.0001}
  g2783: {type: gain, k: 1.0001}
  g2784: {type: gain, k: 1.0001}
  g2785: {type: gain, k: 1.0001}
  g2786: {type: gain, k: 1.0001}
  g2787: {type: gain, k: 1.0001}
  g2788: {type: gain, k: 1.0001}
  g2789: {type: gain, k: 1.0001}
  g2790: {type: gain, k: 1.0001}
  g2791: {type: gain, k: 1.0001}
  g2792: {type: gain, k: 1.0001}
  g2793: {type: gain, k: 1.0001}
  g2794: {type: gain, k: 1.0001}
  g2795: {type: gain, k: 1.0001}
  g2796: {type: gain, k: 1.0001}
  g2797: {type: gain, k: 1.0001}
  g2798: {type: gain, k: 1.0001}
  g2799: {type: gain, k: 1.0001}
  g2800: {type: gain, k: 1.0001}
  g2801: {type: gain, k: 1.0001}
  g2802: {type: gain, k: 1.0001}
  g2803: {type: gain, k: 1.0001}
  g2804: {type: gain, k: 1.0001}
  g2805: {type: gain, k: 1.0001}
  g2806: {type: gain, k: 1.0001}
  g2807: {type: gain, k: 1.0001}
  g2808: {type: gain, k: 1.0001}
  g2809: {type: gain, k: 1.0001}
  g2810: {type: gain, k: 1.0001}
  g2811: {type: gain, k: 1.0001}
  g2812: {type: gain, k: 1.0001}
  g2813: {type: gain, k: 1.0001}
  g2814: {type: gain, k: 1.0001}
  g2815: {type: gain, k: 1.0001}
  g2816: {type: gain, k: 1.0001}
  g2817: {type: gain, k: 1.0001}
  g2818: {type: gain, k: 1.0001}
  g2819: {type: gain, k: 1.0001}
  g2820: {type: gain, k: 1.0001}
  g2821: {type: gain, k: 1.0001}
  g2822: {type: gain, k: 1.0001}
  g2823: {type: gain, k: 1.0001}
  g2824: {type: gain, k: 1.0001}
  g2825: {type: gain, k: 1.0001}
  g2826: {type: gain, k: 1.0001}
  g2827: {type: gain, k: 1.0001}
  g2828: {type: gain, k: 1.0001}
  g2829: {type: gain, k: 1.0001}
  g2830: {type: gain, k: 1.0001}
  g2831: {type: gain, k: 1.0001}
  g2832: {type: gain, k: 1.0001}
  g2833: {type: gain, k: 1.0001}
  g2834: {type: gain, k: 1.0001}
  g2835: {type: gain, k: 1.0001}
  g2836: {type: gain, k: 1.0001}
  g2837: {type: gain, k: 1.0001}
  g2838: {type: gain, k: 1.0001}
  g2839: {type: gain, k: 1.0001}
  g2840: {type: gain, k: 1.0001}
  g2841: {type: gain, k: 1.0001}
  g2842: {type: gain, k: 1.0001}
  g2843: {type: gain, k: 1.0001}
  g2844: {type: gain, k: 1.0001}
  g2845: {type: gain, k: 1.0001}
  g2846: {type: gain, k: 1.0001}
  g2847: {type: gain, k: 1.0001}
  g2848: {type: gain, k: 1.0001}
  g2849: {type: gain, k: 1.0001}
  g2850: {type: gain, k: 1.0001}
  g2851: {type: gain, k: 1.0001}
  g2852: {type: gain, k: 1.0001}
  g2853: {type: gain, k: 1.0001}
  g2854: {type: gain, k: 1.0001}
  g2855: {type: gain, k: 1.0001}
  g2856: {type: gain, k: 1.0001}
  g2857: {type: gain, k: 1.0001}
  g2858: {type: gain, k: 1.0001}
  g2859: {type: gain, k: 1.0001}
  g2860: {type: gain, k: 1.0001}
  g2861: {type: gain, k: 1.0001}
  g2862: {type: gain, k: 1.0001}
  g2863: {type: gain, k: 1.0001}
  g2864: {type: gain, k: 1.0001}
  g2865: {type: gain, k: 1.0001}
  g2866: {type: gain, k: 1.0001}
  g2867: {type: gain, k: 1.0001}
  g2868: {type: gain, k: 1.0001}
  g2869: {type: gain, k: 1.0001}
  g2870: {type: gain, k: 1.0001}
  g2871: {type: gain, k: 1.0001}
  g2872: {type: gain, k: 1.0001}
  g2873: {type: gain, k: 1.0001}
  g2874: {type: gain, k: 1.0001}
  g2875: {type: gain, k: 1.0001}
  g2876: {type: gain, k: 1.0001}
  g2877: {type: gain, k: 1.0001}
  g2878: {type: gain, k: 1.0001}
  g2879: {type: gain, k: 1.0001}
  g2880: {type: gain, k: 1.0001}
  g2881: {type: gain, k: 1.0001}
  g2882: {type: gain, k: 1.0001}
  g2883: {type: gain, k: 1.0001}
  g2884: {type: gain, k: 1.0001}
  g2885: {type: gain, k: 1.0001}
  g2886: {type: gain, k: 1.0001}
  g2887: {type: gain, k: 1.0001}
  g2888: {type: gain, k: 1.0001}
  g2889: {type: gain, k: 1.0001}
  g2890: {type: gain, k: 1.0001}
  g2891: {type: gain, k: 1.0001}
  g2892: {type: gain, k: 1.0001}
  g2893: {type: gain, k: 1.0001}
  g2894: {type: gain, k: 1.0001}
  g2895: {type: gain, k: 1.0001}
  g2896: {type: gain, k: 1.0001}
  g2897: {type: gain, k: 1.0001}
  g2898: {type: gain, k: 1.0001}
  g2899: {type: gain, k: 1.0001}
  g2900: {type: gain, k: 1.0001}
  g2901: {type: gain, k: 1.0001}
  g2902: {type: gain, k: 1.0001}
  g2903: {type: gain, k: 1.0001}
  g2904: {type: gain, k: 1.0001}
  g2905: {type: gain, k: 1.0001}
  g2906: {type: gain, k: 1.0001}
  g2907: {type: gain, k: 1.0001}
  g2908: {type: gain, k: 1.0001}
  g2909: {type: gain, k: 1.0001}
  g2910: {type: gain, k: 1.0001}
  g2911: {type: gain, k: 1.0001}
  g2912: {type: gain, k: 1.0001}
  g2913: {type: gain, k: 1.0001}
  g2914: {type: gain, k: 1.0001}
  g2915: {type: gain, k: 1.0001}
  g2916: {type: gain, k: 1.0001}
  g2917: {type: gain, k: 1.0001}
  g2918: {type: gain, k: 1.0001}
  g2919: {type: gain, k: 1.0001}
  g2920: {type: gain, k: 1.0001}
  g2921: {type: gain, k: 1.0001}
  g2922: {type: gain, k: 1.0001}
  g2923: {type: gain, k: 1.0001}
  g2924: {type: gain, k: 1.0001}
  g2925: {type: gain, k: 1.0001}
  g2926: {type: gain, k: 1.0001}
  g2927: {type: gain, k: 1.0001}
  g2928: {type: gain, k: 1.0001}
  g2929: {type: gain, k: 1.0001}
  g2930: {type: gain, k: 1.0001}
  g2931: {type: gain, k: 1.0001}
  g2932: {type: gain, k: 1.0001}
  g2933: {type: gain, k: 1.0001}
  g2934: {type: gain, k: 1.0001}
  g2935: {type: gain, k: 1.0001}
  g2936: {type: gain, k: 1.0001}
  g2937: {type: gain, k: 1.0001}
  g2938: {type: gain, k: 1.0001}
  g2939: {type: gain, k: 1.0001}
  g2940: {type: gain, k: 1.0001}
  g2941: {type: gain, k: 1.0001}
  g2942: {type: gain, k: 1.0001}
  g2943: {type: gain, k: 1.0001}
  g2944: {type: gain, k: 1.0001}
  g2945: {type: gain, k: 1.0001}
  g2946: {type: gain, k: 1.0001}
  g2947: {type: gain, k: 1.0001}
  g2948: {type: gain, k: 1.0001}
  g2949: {type: gain, k: 1.0001}
  g2950: {type: gain, k: 1.0001}
  g2951: {type: gain, k: 1.0001}
  g2952: {type: gain, k: 1.0001}
  g2953: {type: gain, k: 1.0001}
  g2954: {type: gain, k: 1.0001}
  g2955: {type: gain, k: 1.0001}
  g2956: {type: gain, k: 1.0001}
  g2957: {type: gain, k: 1.0001}
  g2958: {type: gain, k: 1.0001}
  g2959: {type: gain, k: 1.0001}
  g2960: {type: gain, k: 1.0001}
  g2961: {type: gain, k: 1.0001}
  g2962: {type: gain, k: 1.0001}
  g2963: {type: gain, k: 1.0001}
  g2964: {type: gain, k: 1.0001}
  g2965: {type: gain, k: 1.0001}
  g2966: {type: gain, k: 1.0001}
  g2967: {type: gain, k: 1.0001}
  g2968: {type: gain, k: 1.0001}
  g2969: {type: gain, k: 1.0001}
  g2970: {type: gain, k: 1.0001}
  g2971: {type: gain, k: 1.0001}
  g2972: {type: gain, k: 1.0001}
  g2973: {type: gain, k: 1.0001}
  g2974: {type: gain, k: 1.0001}
  g2975: {type: gain, k: 1.0001}
  g2976: {type: gain, k: 1.0001}
  g2977: {type: gain, k: 1.0001}
  g2978: {type: gain, k: 1.0001}
  g2979: {type: gain, k: 1.0001}
  g2980: {type: gain, k: 1.0001}
  g2981: {type: gain, k: 1.0001}
  g2982: {type: gain, k: 1.0001}
  g2983: {type: gain, k: 1.0001}
  g2984: {type: gain, k: 1.0001}
  g2985: {type: gain, k: 1.0001}
  g2986: {type: gain, k: 1.0001}
  g2987: {type: gain, k: 1.0001}
  g2988: {type: gain, k: 1.0001}
  g2989: {type: gain, k: 1.0001}
  g2990: {type: gain, k: 1.0001}
  g2991: {type: gain, k: 1.0001}
  g2992: {type: gain, k: 1.0001}
  g2993: {type: gain, k: 1.0001}
  g2994: {type: gain, k: 1.0001}
  g2995: {type: gain, k: 1.0001}
  g2996: {type: gain, k: 1.0001}
  g2997: {type: gain, k: 1.0001}
  g2998: {type: gain, k: 1.0001}
  g2999: {type: gain, k: 1.0001}
  g3000: {type: gain, k: 1.0001}
  g3001: {type: gain, k: 1.0001}
  g3002: {type: gain, k: 1.0001}
  g3003: {type: gain, k: 1.0001}
  g3004: {type: gain, k: 1.0001}
  g3005: {type: gain, k: 1.0001}
  g3006: {type: gain, k: 1.0001}
  g3007: {type: gain, k: 1.0001}
  g3008: {type: gain, k: 1.0001}
  g3009: {type: gain, k: 1.0001}
  g3010: {type: gain, k: 1.0001}
  g3011: {type: gain, k: 1.0001}
  g3012: {type: gain, k: 1.0001}
  g3013: {type: gain, k: 1.0001}
  g3014: {type: gain, k: 1.0001}
  g3015: {type: gain, k: 1.0001}
  g3016: {type: gain, k: 1.0001}
  g3017: {type: gain, k: 1.0001}
  g3018: {type: gain, k: 1.0001}
  g3019: {type: gain, k: 1.0001}
  g3020: {type: gain, k: 1.0001}
  g3021: {type: gain, k: 1.0001}
  g3022: {type: gain, k: 1.0001}
  g3023: {type: gain, k: 1.0001}
  g3024: {type: gain, k: 1.0001}
  g3025: {type: gain, k: 1.0001}
  g3026: {type: gain, k: 1.0001}
  g3027: {type: gain, k: 1.0001}
  g3028: {type: gain, k: 1.0001}
  g3029: {type: gain, k: 1.0001}
  g3030: {type: gain, k: 1.0001}
  g3031: {type: gain, k: 1.0001}
  g3032: {type: gain, k: 1.0001}
  g3033: {type: gain, k: 1.0001}
  g3034: {type: gain, k: 1.0001}
  g3035: {type: gain, k: 1.0001}
  g3036: {type: gain, k: 1.0001}
  g3037: {type: gain, k: 1.0001}
  g3038: {type: gain, k: 1.0001}
  g3039: {type: gain, k: 1.0001}
  g3040: {type: gain, k: 1.0001}
  g3041: {type: gain, k: 1.0001}
  g3042: {type: gain, k: 1.0001}
  g3043: {type: gain, k: 1.0001}
  g3044: {type: gain, k: 1.0001}
  g3045: {type: gain, k: 1.0001}
  g3046: {type: gain, k: 1.0001}
  g3047: {type: gain, k: 1.0001}
  g3048: {type: gain, k: 1.0001}
  g3049: {type: gain, k: 1.0001}
  g3050: {type: gain, k: 1.0001}
  g3051: {type: gain, k: 1.0001}
  g3052: {type: gain, k: 1.0001}
  g3053: {type: gain, k: 1.0001}
  g3054: {type: gain, k: 1.0001}
  g3055: {type: gain, k: 1.0001}
  g3056: {type: gain, k: 1.0001}
  g3057: {type: gain, k: 1.0001}
  g3058: {type: gain, k: 1.0001}
  g3059: {type: gain, k: 1.0001}
  g3060: {type: gain, k: 1.0001}
  g3061: {type: gain, k: 1.0001}
  g3062: {type: gain, k: 1.0001}
  g3063: {type: gain, k: 1.0001}
  g3064: {type: gain, k: 1.0001}
  g3065: {type: gain, k: 1.0001}
  g3066: {type: gain, k: 1.0001}
  g3067: {type: gain, k: 1.0001}
  g3068: {type: gain, k: 1.0001}
  g3069: {type: gain, k: 1.0001}
  g3070: {type: gain, k: 1.0001}
  g3071: {type: gain, k: 1.0001}
  g3072: {type: gain, k: 1.0001}
  g3073: {type: gain, k: 1.0001}
  g3074: {type: gain, k: 1.0001}
  g3075: {type: gain, k: 1.0001}
  g3076: {type: gain, k: 1.0001}
  g3077: {type: gain, k: 1.0001}
  g3078: {type: gain, k: 1.0001}
  g3079: {type: gain, k: 1.0001}
  g3080: {type: gain, k: 1.0001}
  g3081: {type: gain, k: 1.0001}
  g3082: {type: gain, k: 1.0001}
  g3083: {type: gain, k: 1.0001}
  g3084: {type: gain, k: 1.0001}
  g3085: {type: gain, k: 1.0001}
  g3086: {type: gain, k: 1.0001}
  g3087: {type: gain, k: 1.0001}
  g3088: {type: gain, k: 1.0001}
  g3089: {type: gain, k: 1.0001}
  g3090: {type: gain, k: 1.0001}
  g3091: {type: gain, k: 1.0001}
  g3092: {type: gain, k: 1.0001}
  g3093: {type: gain, k: 1.0001}
  g3094: {type: gain, k: 1.0001}
  g3095: {type: gain, k: 1.0001}
  g3096: {type: gain, k: 1.0001}
  g3097: {type: gain, k: 1.0001}
  g3098: {type: gain, k: 1.0001}
  g3099: {type: gain, k: 1.0001}
  g3100: {type: gain, k: 1.0001}
  g3101: {type: gain, k: 1.0001}
  g3102: {type: gain, k: 1.0001}
  g3103: {type: gain, k: 1.0001}
  g3104: {type: gain, k: 1.0001}
  g3105: {type: gain, k: 1.0001}
  g3106: {type: gain, k: 1.0001}
  g3107: {type: gain, k: 1.0001}
  g3108: {type: gain, k: 1.0001}
  g3109: {type: gain, k: 1.0001}
  g3110: {type: gain, k: 1.0001}
  g3111: {type: gain, k: 1.0001}
  g3112: {type: gain, k: 1.0001}
  g3113: {type: gain, k: 1.0001}
  g3114: {type: gain, k: 1.0001}
  g3115: {type: gain, k: 1.0001}
  g3116: {type: gain, k: 1.0001}
  g3117: {type: gain, k: 1.0001}
  g3118: {type: gain, k: 1.0001}
  g3119: {type: gain, k: 1.0001}
  g3120: {type: gain, k: 1.0001}
  g3121: {type: gain, k: 1.0001}
  g3122: {type: gain, k: 1.0001}
  g3123: {type: gain, k: 1.0001}
  g3124: {type: gain, k: 1.0001}
  g3125: {type: gain, k: 1.0001}
  g3126: {type: gain, k: 1.0001}
  g3127: {type: gain, k: 1.0001}
  g3128: {type: gain, k: 1.0001}
  g3129: {type: gain, k: 1.0001}
  g3130: {type: gain, k: 1.0001}
  g3131: {type: gain, k: 1.0001}
  g3132: {type: gain, k: 1.0001}
  g3133: {type: gain, k: 1.0001}
  g3134: {type: gain, k: 1.0001}
  g3135: {type: gain, k: 1.0001}
  g3136: {type: gain, k: 1.0001}
  g3137: {type: gain, k: 1.0001}
  g3138: {type: gain, k: 1.0001}
  g3139: {type: gain, k: 1.0001}
  g3140: {type: gain, k: 1.0001}
  g3141: {type: gain, k: 1.0001}
  g3142: {type: gain, k: 1.0001}
  g3143: {type: gain, k: 1.0001}
  g3144: {type: gain, k: 1.0001}
  g3145: {type: gain, k: 1.0001}
  g3146: {type: gain, k: 1.0001}
  g3147: {type: gain, k: 1.0001}
  g3148: {type: gain, k: 1.0001}
  g3149: {type: gain, k: 1.0001}
  g3150: {type: gain, k: 1.0001}
  g3151: {type: gain, k: 1.0001}
  g3152: {type: gain, k: 1.0001}
  g3153: {type: gain, k: 1.0001}
  g3154: {type: gain, k: 1.0001}
  g3155: {type: gain, k: 1.0001}
  g3156: {type: gain, k: 1.0001}
  g3157: {type: gain, k: 1.0001}
  g3158: {type: gain, k: 1.0001}
  g3159: {type: gain, k: 1.0001}
  g3160: {type: gain, k: 1.0001}
  g3161: {type: gain, k: 1.0001}
  g3162: {type: gain, k: 1.0001}
  g3163: {type: gain, k: 1.0001}
  g3164: {type: gain, k: 1.0001}
  g3165: {type: gain, k: 1.0001}
  g3166: {type: gain, k: 1.0001}
  g3167: {type: gain, k: 1.0001}
  g3168: {type: gain, k: 1.0001}
  g3169: {type: gain, k: 1.0001}
  g3170: {type: gain, k: 1.0001}
  g3171: {type: gain, k: 1.0001}
  g3172: {type: gain, k: 1.0001}
  g3173: {type: gain, k: 1.0001}
  g3174: {type: gain, k: 1.0001}
  g3175: {type: gain, k: 1.0001}
  g3176: {type: gain, k: 1.0001}
  g3177: {type: gain, k: 1.0001}
  g3178: {type: gain, k: 1.0001}
  g3179: {type: gain, k: 1.0001}
  g3180: {type: gain, k: 1.0001}
  g3181: {type: gain, k: 1.0001}
  g3182: {type: gain, k: 1.0001}
  g3183: {type: gain, k: 1.0001}
  g3184: {type: gain, k: 1.0001}
  g3185: {type: gain, k: 1.0001}
  g3186: {type: gain, k: 1.0001}
  g3187: {type: gain, k: 1.0001}
  g3188: {type: gain, k: 1.0001}
  g3189: {type: gain, k: 1.0001}
  g3190: {type: gain, k: 1.0001}
  g3191: {type: gain, k: 1.0001}
  g3192: {type: gain, k: 1.0001}
  g3193: {type: gain, k: 1.0001}
  g3194: {type: gain, k: 1.0001}
  g3195: {type: gain, k: 1.0001}
  g3196: {type: gain, k: 1.0001}
  g3197: {type: gain, k: 1.0001}
  g3198: {type: gain, k: 1.0001}
  g3199: {type: gain, k: 1.0001}
  g3200: {type: gain, k: 1.0001}
  g3201: {type: gain, k: 1.0001}
  g3202: {type: gain, k: 1.0001}
  g3203: {type: gain, k: 1.0001}
  g3204: {type: gain, k: 1.0001}
  g3205: {type: gain, k: 1.0001}
  g3206: {type: gain, k: 1.0001}
  g3207: {type: gain, k: 1.0001}
  g3208: {type: gain, k: 1.0001}
  g3209: {type: gain, k: 1.0001}
  g3210: {type: gain, k: 1.0001}
  g3211: {type: gain, k: 1.0001}
  g3212: {type: gain, k: 1.0001}
  g3213: {type: gain, k: 1.0001}
  g3214: {type: gain, k: 1.0001}
  g3215: {type: gain, k: 1.0001}
  g3216: {type: gain, k: 1.0001}
  g3217: {type: gain, k: 1.0001}
  g3218: {type: gain, k: 1.0001}
  g3219: {type: gain, k: 1.0001}
  g3220: {type: gain, k: 1.0001}
  g3221: {type: gain, k: 1.0001}
  g3222: {type: gain, k: 1.0001}
  g3223: {type: gain, k: 1.0001}
  g3224: {type: gain, k: 1.0001}
  g3225: {type: gain, k: 1.0001}
  g3226: {type: gain, k: 1.0001}
  g3227: {type: gain, k: 1.0001}
  g3228: {type: gain, k: 1.0001}
  g3229: {type: gain, k: 1.0001}
  g3230: {type: gain, k: 1.0001}
  g3231: {type: gain, k: 1.0001}
  g3232: {type: gain, k: 1.0001}
  g3233: {type: gain, k: 1.0001}
  g3234: {type: gain, k: 1.0001}
  g3235: {type: gain, k: 1.0001}
  g3236: {type: gain, k: 1.0001}
  g3237: {type: gain, k: 1.0001}
  g3238: {type: gain, k: 1.0001}
  g3239: {type: gain, k: 1.0001}
  g3240: {type: gain, k: 1.0001}
  g3241: {type: gain, k: 1.0001}
  g3242: {type: gain, k: 1.0001}
  g3243: {type: gain, k: 1.0001}
  g3244: {type: gain, k: 1.0001}
  g3245: {type: gain, k: 1.0001}
  g3246: {type: gain, k: 1.0001}
  g3247: {type: gain, k: 1.0001}
  g3248: {type: gain, k: 1.0001}
  g3249: {type: gain, k: 1.0001}
  g3250: {type: gain, k: 1.0001}
  g3251: {type: gain, k: 1.0001}
  g3252: {type: gain, k: 1.0001}
  g3253: {type: gain, k: 1.0001}
  g3254: {type: gain, k: 1.0001}
  g3255: {type: gain, k: 1.0001}
  g3256: {type: gain, k: 1.0001}
  g3257: {type: gain, k: 1.0001}
  g3258: {type: gain, k: 1.0001}
  g3259: {type: gain, k: 1.0001}
  g3260: {type: gain, k: 1.0001}
  g3261: {type: gain, k: 1.0001}
  g3262: {type: gain, k: 1.0001}
  g3263: {type: gain, k: 1.0001}
  g3264: {type: gain, k: 1.0001}
  g3265: {type: gain, k: 1.0001}
  g3266: {type: gain, k: 1.0001}
  g3267: {type: gain, k: 1.0001}
  g3268: {type: gain, k: 1.0001}
  g3269: {type: gain, k: 1.0001}
  g3270: {type: gain, k: 1.0001}
  g3271: {type: gain, k: 1.0001}
  g3272: {type: gain, k: 1.0001}
  g3273: {type: gain, k: 1.0001}
  g3274: {type: gain, k: 1.0001}
  g3275: {type: gain, k: 1.0001}
  g3276: {type: gain, k: 1.0001}
  g3277: {type: gain, k: 1.0001}
  g3278: {type: gain, k: 1.0001}
  g3279: {type: gain, k: 1.0001}
  g3280: {type: gain, k: 1.0001}
  g3281: {type: gain, k: 1.0001}
  g3282: {type: gain, k: 1.0001}
  g3283: {type: gain, k: 1.0001}
  g3284: {type: gain, k: 1.0001}
  g3285: {type: gain, k: 1.0001}
  g3286: {type: gain, k: 1.0001}
  g3287: {type: gain, k: 1.0001}
  g3288: {type: gain, k: 1.0001}
  g3289: {type: gain, k: 1.0001}
  g3290: {type: gain, k: 1.0001}
  g3291: {type: gain, k: 1.0001}
  g3292: {type: gain, k: 1.0001}
  g3293: {type: gain, k: 1.0001}
  g3294: {type: gain, k: 1.0001}
  g3295: {type: gain, k: 1.0001}
  g3296: {type: gain, k: 1.0001}
  g3297: {type: gain, k: 1.0001}
  g3298: {type: gain, k: 1.0001}
  g3299: {type: gain, k: 1.0001}
  g3300: {type: gain, k: 1.0001}
  g3301: {type: gain, k: 1.0001}
  g3302: {type: gain, k: 1.0001}
  g3303: {type: gain, k: 1.0001}
  g3304: {type: gain, k: 1.0001}
  g3305: {type: gain, k: 1.0001}
  g3306: {type: gain, k: 1.0001}
  g3307: {type: gain, k: 1.0001}
  g3308: {type: gain, k: 1.0001}
  g3309: {type: gain, k: 1.0001}
  g3310: {type: gain, k: 1.0001}
  g3311: {type: gain, k: 1.0001}
  g3312: {type: gain, k: 1.0001}
  g3313: {type: gain, k: 1.0001}
  g3314: {type: gain, k: 1.0001}
  g3315: {type: gain, k: 1.0001}
  g3316: {type: gain, k: 1.0001}
  g3317: {type: gain, k: 1.0001}
  g3318: {type: gain, k: 1.0001}
  g3319: {type: gain, k: 1.0001}
  g3320: {type: gain, k: 1.0001}
  g3321: {type: gain, k: 1.0001}
  g3322: {type: gain, k: 1.0001}
  g3323: {type: gain, k: 1.0001}
  g3324: {type: gain, k: 1.0001}
  g3325: {type: gain, k: 1.0001}
  g3326: {type: gain, k: 1.0001}
  g3327: {type: gain, k: 1.0001}
  g3328: {type: gain, k: 1.0001}
  g3329: {type: gain, k: 1.0001}
  g3330: {type: gain, k: 1.0001}
  g3331: {type: gain, k: 1.0001}
  g3332: {type: gain, k: 1.0001}
  g3333: {type: gain, k: 1.0001}
  g3334: {type: gain, k: 1.0001}
  g3335: {type: gain, k: 1.0001}
  g3336: {type: gain, k: 1.0001}
  g3337: {type: gain, k: 1.0001}
  g3338: {type: gain, k: 1.0001}
  g3339: {type: gain, k: 1.0001}
  g3340: {type: gain, k: 1.0001}
  g3341: {type: gain, k: 1.0001}
  g3342: {type: gain, k: 1.0001}
  g3343: {type: gain, k: 1.0001}
  g3344: {type: gain, k: 1.0001}
  g3345: {type: gain, k: 1.0001}
  g3346: {type: gain, k: 1.0001}
  g3347: {type: gain, k: 1.0001}
  g3348: {type: gain, k: 1.0001}
  g3349: {type: gain, k: 1.0001}
  g3350: {type: gain, k: 1.0001}
  g3351: {type: gain, k: 1.0001}
  g3352: {type: gain, k: 1.0001}
  g3353: {type: gain, k: 1.0001}
  g3354: {type: gain, k: 1.0001}
  g3355: {type: gain, k: 1.0001}
  g3356: {type: gain, k: 1.0001}
  g3357: {type: gain, k: 1.0001}
  g3358: {type: gain, k: 1.0001}
  g3359: {type: gain, k: 1.0001}
  g3360: {type: gain, k: 1.0001}
  g3361: {type: gain, k: 1.0001}
  g3362: {type: gain, k: 1.0001}
  g3363: {type: gain, k: 1.0001}
  g3364: {type: gain, k: 1.0001}
  g3365: {type: gain, k: 1.0001}
  g3366: {type: gain, k: 1.0001}
  g3367: {type: gain, k: 1.0001}
  g3368: {type: gain, k: 1.0001}
  g3369: {type: gain, k: 1.0001}
  g3370: {type: gain, k: 1.0001}
  g3371: {type: gain, k: 1.0001}
  g3372: {type: gain, k: 1.0001}
  g3373: {type: gain, k: 1.0001}
  g3374: {type: gain, k: 1.0001}
  g3375: {type: gain, k: 1.0001}
  g3376: {type: gain, k: 1.0001}
  g3377: {type: gain, k: 1.0001}
  g3378: {type: gain, k: 1.0001}
  g3379: {type: gain, k: 1.0001}
  g3380: {type: gain, k: 1.0001}
  g3381: {type: gain, k: 1.0001}
  g3382: {type: gain, k: 1.0001}
  g3383: {type: gain, k: 1.0001}
  g3384: {type: gain, k: 1.0001}
  g3385: {type: gain, k: 1.0001}
  g3386: {type: gain, k: 1.0001}
  g3387: {type: gain, k: 1.0001}
  g3388: {type: gain, k: 1.0001}
  g3389: {type: gain, k: 1.0001}
  g3390: {type: gain, k: 1.0001}
  g3391: {type: gain, k: 1.0001}
  g3392: {type: gain, k: 1.0001}
  g3393: {type: gain, k: 1.0001}
  g3394: {type: gain, k: 1.0001}
  g3395: {type: gain, k: 1.0001}
  g3396: {type: gain, k: 1.0001}
  g3397: {type: gain, k: 1.0001}
  g3398: {type: gain, k: 1.0001}
  g3399: {type: gain, k: 1.0001}
  g3400: {type: gain, k: 1.0001}
  g3401: {type: gain, k: 1.0001}
  g3402: {type: gain, k: 1.0001}
  g3403: {type: gain, k: 1.0001}
  g3404: {type: gain, k: 1.0001}
  g3405: {type: gain, k: 1.0001}
  g3406: {type: gain, k: 1.0001}
  g3407: {type: gain, k: 1.0001}
  g3408: {type: gain, k: 1.0001}
  g3409: {type: gain, k: 1.0001}
  g3410: {type: gain, k: 1.0001}
  g3411: {type: gain, k: 1.0001}
  g3412: {type: gain, k: 1.0001}
  g3413: {type: gain, k: 1.0001}
  g3414: {type: gain, k: 1.0001}
  g3415: {type: gain, k: 1.0001}
  g3416: {type: gain, k: 1.0001}
  g3417: {type: gain, k: 1.0001}
  g3418: {type: gain, k: 1.0001}
  g3419: {type: gain, k: 1.0001}
  g3420: {type: gain, k: 1.0001}
  g3421: {type: gain, k: 1.0001}
  g3422: {type: gain, k: 1.0001}
  g3423: {type: gain, k: 1.0001}
  g3424: {type: gain, k: 1.0001}
  g3425: {type: gain, k: 1.0001}
  g3426: {type: gain, k: 1.0001}
  g3427: {type: gain, k: 1.0001}
  g3428: {type: gain, k: 1.0001}
  g3429: {type: gain, k: 1.0001}
  g3430: {type: gain, k: 1.0001}
  g3431: {type: gain, k: 1.0001}
  g3432: {type: gain, k: 1.0001}
  g3433: {type: gain, k: 1.0001}
  g3434: {type: gain, k: 1.0001}
  g3435: {type: gain, k: 1.0001}
  g3436: {type: gain, k: 1.0001}
  g3437: {type: gain, k: 1.0001}
  g3438: {type: gain, k: 1.0001}
  g3439: {type: gain, k: 1.0001}
  g3440: {type: gain, k: 1.0001}
  g3441: {type: gain, k: 1.0001}
  g3442: {type: gain, k: 1.0001}
  g3443: {type: gain, k: 1.0001}
  g3444: {type: gain, k: 1.0001}
  g3445: {type: gain, k: 1.0001}
  g3446: {type: gain, k: 1.0001}
  g3447: {type: gain, k: 1.0001}
  g3448: {type: gain, k: 1.0001}
  g3449: {type: gain, k: 1.0001}
  g3450: {type: gain, k: 1.0001}
  g3451: {type: gain, k: 1.0001}
  g3452: {type: gain, k: 1.0001}
  g3453: {type: gain, k: 1.0001}
  g3454: {type: gain, k: 1.0001}
  g3455: {type: gain, k: 1.0001}
  g3456: {type: gain, k: 1.0001}
  g3457: {type: gain, k: 1.0001}
  g3458: {type: gain, k: 1.0001}
  g3459: {type: gain, k: 1.0001}
  g3460: {type: gain, k: 1.0001}
  g3461: {type: gain, k: 1.0001}
  g3462: {type: gain, k: 1.0001}
  g3463: {type: gain, k: 1.0001}
  g3464: {type: gain, k: 1.0001}
  g3465: {type: gain, k: 1.0001}
  g3466: {type: gain, k: 1.0001}
  g3467: {type: gain, k: 1.0001}
  g3468: {type: gain, k: 1.0001}
  g3469: {type: gain, k: 1.0001}
  g3470: {type: gain, k: 1.0001}
  g3471: {type: gain, k: 1.0001}
  g3472: {type: gain, k: 1.0001}
  g3473: {type: gain, k: 1.0001}
  g3474: {type: gain, k: 1.0001}
  g3475: {type: gain, k: 1.0001}
  g3476: {type: gain, k: 1.0001}
  g3477: {type: gain, k: 1.0001}
  g3478: {type: gain, k: 1.0001}
  g3479: {type: gain, k: 1.0001}
  g3480: {type: gain, k: 1.0001}
  g3481: {type: gain, k: 1.0001}
  g3482: {type: gain, k: 1.0001}
  g3483: {type: gain, k: 1.0001}
  g3484: {type: gain, k: 1.0001}
  g3485: {type: gain, k: 1.0001}
  g3486: {type: gain, k: 1.0001}
  g3487: {type: gain, k: 1.0001}
  g3488: {type: gain, k: 1.0001}
  g3489: {type: gain, k: 1.0001}
  g3490: {type: gain, k: 1.0001}
  g3491: {type: gain, k: 1.0001}
  g3492: {type: gain, k: 1.0001}
  g3493: {type: gain, k: 1.0001}
  g3494: {type: gain, k: 1.0001}
  g3495: {type: gain, k: 1.0001}
  g3496: {type: gain, k: 1.0001}
  g3497: {type: gain, k: 1.0001}
  g3498: {type: gain, k: 1.0001}
  g3499: {type: gain, k: 1.0001}
  g3500: {type: gain, k: 1.0001}
  g3501: {type: gain, k: 1.0001}
  g3502: {type: gain, k: 1.0001}
  g3503: {type: gain, k: 1.0001}
  g3504: {type: gain, k: 1.0001}
  g3505: {type: gain, k: 1.0001}
  g3506: {type: gain, k: 1.0001}
  g3507: {type: gain, k: 1.0001}
  g3508: {type: gain, k: 1.0001}
  g3509: {type: gain, k: 1.0001}
  g3510: {type: gain, k: 1.0001}
  g3511: {type: gain, k: 1.0001}
  g3512: {type: gain, k: 1.0001}
  g3513: {type: gain, k: 1.0001}
  g3514: {type: gain, k: 1.0001}
  g3515: {type: gain, k: 1.0001}
  g3516: {type: gain, k: 1.0001}
  g3517: {type: gain, k: 1.0001}
  g3518: {type: gain, k: 1.0001}
  g3519: {type: gain, k: 1.0001}
  g3520: {type: gain, k: 1.0001}
  g3521: {type: gain, k: 1.0001}
  g3522: {type: gain, k: 1.0001}
  g3523: {type: gain, k: 1.0001}
  g3524: {type: gain, k: 1.0001}
  g3525: {type: gain, k: 1.0001}
  g3526: {type: gain, k: 1.0001}
  g3527: {type: gain, k: 1.0001}
  g3528: {type: gain, k: 1.0001}
  g3529: {type: gain, k: 1.0001}
  g3530: {type: gain, k: 1.0001}
  g3531: {type: gain, k: 1.0001}
  g3532: {type: gain, k: 1.0001}
  g3533: {type: gain, k: 1.0001}
  g3534: {type: gain, k: 1.0001}
  g3535: {type: gain, k: 1.0001}
  g3536: {type: gain, k: 1.0001}
  g3537: {type: gain, k: 1.0001}
  g3538: {type: gain, k: 1.0001}
  g3539: {type: gain, k: 1.0001}
  g3540: {type: gain, k: 1.0001}
  g3541: {type: gain, k: 1.0001}
  g3542: {type: gain, k: 1.0001}
  g3543: {type: gain, k: 1.0001}
  g3544: {type: gain, k: 1.0001}
  g3545: {type: gain, k: 1.0001}
  g3546: {type: gain, k: 1.0001}
  g3547: {type: gain, k: 1.0001}
  g3548: {type: gain, k: 1.0001}
  g3549: {type: gain, k: 1.0001}
  g3550: {type: gain, k: 1.0001}
  g3551: {type: gain, k: 1.0001}
  g3552: {type: gain, k: 1.0001}
  g3553: {type: gain, k: 1.0001}
  g3554: {type: gain, k: 1.0001}
  g3555: {type: gain, k: 1.0001}
  g3556: {type: gain, k: 1.0001}
  g3557: {type: gain, k: 1.0001}
  g3558: {type: gain, k: 1.0001}
  g3559: {type: gain, k: 1.0001}
  g3560: {type: gain, k: 1.0001}
  g3561: {type: gain, k: 1.0001}
  g3562: {type: gain, k: 1.0001}
  g3563: {type: gain, k: 1.0001}
  g3564: {type: gain, k: 1.0001}
  g3565: {type: gain, k: 1.0001}
  g3566: {type: gain, k: 1.0001}
  g3567: {type: gain, k: 1.0001}
  g3568: {type: gain, k: 1.0001}
  g3569: {type: gain, k: 1.0001}
  g3570: {type: gain, k: 1.0001}
  g3571: {type: gain, k: 1.0001}
  g3572: {type: gain, k: 1.0001}
  g3573: {type: gain, k: 1.0001}
  g3574: {type: gain, k: 1.0001}
  g3575: {type: gain, k: 1.0001}
  g3576: {type: gain, k: 1.0001}
  g3577: {type: gain, k: 1.0001}
  g3578: {type: gain, k: 1.0001}
  g3579: {type: gain, k: 1.0001}
  g3580: {type: gain, k: 1.0001}
  g3581: {type: gain, k: 1.0001}
  g3582: {type: gain, k: 1.0001}
  g3583: {type: gain, k: 1.0001}
  g3584: {type: gain, k: 1.0001}
  g3585: {type: gain, k: 1.0001}
  g3586: {type: gain, k: 1.0001}
  g3587: {type: gain, k: 1.0001}
  g3588: {type: gain, k: 1.0001}
  g3589: {type: gain, k: 1.0001}
  g3590: {type: gain, k: 1.0001}
  g3591: {type: gain, k: 1.0001}
  g3592: {type: gain, k: 1.0001}
  g3593: {type: gain, k: 1.0001}
  g3594: {type: gain, k: 1.0001}
  g3595: {type: gain, k: 1.0001}
  g3596: {type: gain, k: 1.0001}
  g3597: {type: gain, k: 1.0001}
  g3598: {type: gain, k: 1.0001}
  g3599: {type: gain, k: 1.0001}
  g3600: {type: gain, k: 1.0001}
  g3601: {type: gain, k: 1.0001}
  g3602: {type: gain, k: 1.0001}
  g3603: {type: gain, k: 1.0001}
  g3604: {type: gain, k: 1.0001}
  g3605: {type: gain, k: 1.0001}
  g3606: {type: gain, k: 1.0001}
  g3607: {type: gain, k: 1.0001}
  g3608: {type: gain, k: 1.0001}
  g3609: {type: gain, k: 1.0001}
  g3610: {type: gain, k: 1.0001}
  g3611: {type: gain, k: 1.0001}
  g3612: {type: gain, k: 1.0001}
  g3613: {type: gain, k: 1.0001}
  g3614: {type: gain, k: 1.0001}
  g3615: {type: gain, k: 1.0001}
  g3616: {type: gain, k: 1.0001}
  g3617: {type: gain, k: 1.0001}
  g3618: {type: gain, k: 1.0001}
  g3619: {type: gain, k: 1.0001}
  g3620: {type: gain, k: 1.0001}
  g3621: {type: gain, k: 1.0001}
  g3622: {type: gain, k: 1.0001}
  g3623: {type: gain, k: 1.0001}
  g3624: {type: gain, k: 1.0001}
  g3625: {type: gain, k: 1.0001}
  g3626: {type: gain, k: 1.0001}
  g3627: {type: gain, k: 1.0001}
  g3628: {type: gain, k: 1.0001}
  g3629: {type: gain, k: 1.0001}
  g3630: {type: gain, k: 1.0001}
  g3631: {type: gain, k: 1.0001}
  g3632: {type: gain, k: 1.0001}
  g3633: {type: gain, k: 1.0001}
  g3634: {type: gain, k: 1.0001}
  g3635: {type: gain, k: 1.0001}
  g3636: {type: gain, k: 1.0001}
  g3637: {type: gain, k: 1.0001}
  g3638: {type: gain, k: 1.0001}
  g3639: {type: gain, k: 1.0001}
  g3640: {type: gain, k: 1.0001}
  g3641: {type: gain, k: 1.0001}
  g3642: {type: gain, k: 1.0001}
  g3643: {type: gain, k: 1.0001}
  g3644: {type: gain, k: 1.0001}
  g3645: {type: gain, k: 1.0001}
  g3646: {type: gain, k: 1.0001}
  g3647: {type: gain, k: 1.0001}
  g3648: {type: gain, k: 1.0001}
  g3649: {type: gain, k: 1.0001}
  g3650: {type: gain, k: 1.0001}
  g3651: {type: gain, k: 1.0001}
  g3652: {type: gain, k: 1.0001}
  g3653: {type: gain, k: 1.0001}
  g3654: {type: gain, k: 1.0001}
  g3655: {type: gain, k: 1.0001}
  g3656: {type: gain, k: 1.0001}
  g3657: {type: gain, k: 1.0001}
  g3658: {type: gain, k: 1.0001}
  g3659: {type: gain, k: 1.0001}
  g3660: {type: gain, k: 1.0001}
  g3661: {type: gain, k: 1.0001}
  g3662: {type: gain, k: 1.0001}
  g3663: {type: gain, k: 1.0001}
  g3664: {type: gain, k: 1.0001}
  g3665: {type: gain, k: 1.0001}
  g3666: {type: gain, k: 1.0001}
  g3667: {type: gain, k: 1.0001}
  g3668: {type: gain, k: 1.0001}
  g3669: {type: gain, k: 1.0001}
  g3670: {type: gain, k: 1.0001}
  g3671: {type: gain, k: 1.0001}
  g3672: {type: gain, k: 1.0001}
  g3673: {type: gain, k: 1.0001}
  g3674: {type: gain, k: 1.0001}
  g3675: {type: gain, k: 1.0001}
  g3676: {type: gain, k: 1.0001}
  g3677: {type: gain, k: 1.0001}
  g3678: {type: gain, k: 1.0001}
  g3679: {type: gain, k: 1.0001}
  g3680: {type: gain, k: 1.0001}
  g3681: {type: gain, k: 1.0001}
  g3682: {type: gain, k: 1.0001}
  g3683: {type: gain, k: 1.0001}
  g3684: {type: gain, k: 1.0001}
  g3685: {type: gain, k: 1.0001}
  g3686: {type: gain, k: 1.0001}
  g3687: {type: gain, k: 1.0001}
  g3688: {type: gain, k: 1.0001}
  g3689: {type: gain, k: 1.0001}
  g3690: {type: gain, k: 1.0001}
  g3691: {type: gain, k: 1.0001}
  g3692: {type: gain, k: 1.0001}
  g3693: {type: gain, k: 1.0001}
  g3694: {type: gain, k: 1.0001}
  g3695: {type: gain, k: 1.0001}
  g3696: {type: gain, k: 1.0001}
  g3697: {type: gain, k: 1.0001}
  g3698: {type: gain, k: 1.0001}
  g3699: {type: gain, k: 1.0001}
  g3700: {type: gain, k: 1.0001}
  g3701: {type: gain, k: 1.0001}
  g3702: {type: gain, k: 1.0001}
  g3703: {type: gain, k: 1.0001}
  g3704: {type: gain, k: 1.0001}
  g3705: {type: gain, k: 1.0001}
  g3706: {type: gain, k: 1.0001}
  g3707: {type: gain, k: 1.0001}
  g3708: {type: gain, k: 1.0001}
  g3709: {type: gain, k: 1.0001}
  g3710: {type: gain, k: 1.0001}
  g3711: {type: gain, k: 1.0001}
  g3712: {type: gain, k: 1.0001}
  g3713: {type: gain, k: 1.0001}
  g3714: {type: gain, k: 1.0001}
  g3715: {type: gain, k: 1.0001}
  g3716: {type: gain, k: 1.0001}
  g3717: {type: gain, k: 1.0001}
  g3718: {type: gain, k: 1.0001}
  g3719: {type: gain, k: 1.0001}
  g3720: {type: gain, k: 1.0001}
  g3721: {type: gain, k: 1.0001}
  g3722: {type: gain, k: 1.0001}
  g3723: {type: gain, k: 1.0001}
  g3724: {type: gain, k: 1.0001}
  g3725: {type: gain, k: 1.0001}
  g3726: {type: gain, k: 1.0001}
  g3727: {type: gain, k: 1.0001}
  g3728: {type: gain, k: 1.0001}
  g3729: {type: gain, k: 1.0001}
  g3730: {type: gain, k: 1.0001}
  g3731: {type: gain, k: 1.0001}
  g3732: {type: gain, k: 1.0001}
  g3733: {type: gain, k: 1.0001}
  g3734: {type: gain, k: 1.0001}
  g3735: {type: gain, k: 1.0001}
  g3736: {type: gain, k: 1.0001}
  g3737: {type: gain, k: 1.0001}
  g3738: {type: gain, k: 1.0001}
  g3739: {type: gain, k: 1.0001}
  g3740: {type: gain, k: 1.0001}
  g3741: {type: gain, k: 1.0001}
  g3742: {type: gain, k: 1.0001}
  g3743: {type: gain, k: 1.0001}
  g3744: {type: gain, k: 1.0001}
  g3745: {type: gain, k: 1.0001}
  g3746: {type: gain, k: 1.0001}
  g3747: {type: gain, k: 1.0001}
  g3748: {type: gain, k: 1.0001}
  g3749: {type: gain, k: 1.0001}
  g3750: {type: gain, k: 1.0001}
  g3751: {type: gain, k: 1.0001}
  g3752: {type: gain, k: 1.0001}
  g3753: {type: gain, k: 1.0001}
  g3754: {type: gain, k: 1.0001}
  g3755: {type: gain, k: 1.0001}
  g3756: {type: gain, k: 1.0001}
  g3757: {type: gain, k: 1.0001}
  g3758: {type: gain, k: 1.0001}
  g3759: {type: gain, k: 1.0001}
  g3760: {type: gain, k: 1.0001}
  g3761: {type: gain, k: 1.0001}
  g3762: {type: gain, k: 1.0001}
  g3763: {type: gain, k: 1.0001}
  g3764: {type: gain, k: 1.0001}
  g3765: {type: gain, k: 1.0001}
  g3766: {type: gain, k: 1.0001}
  g3767: {type: gain, k: 1.0001}
  g3768: {type: gain, k: 1.0001}
  g3769: {type: gain, k: 1.0001}
  g3770: {type: gain, k: 1.0001}
  g3771: {type: gain, k: 1.0001}
  g3772: {type: gain, k: 1.0001}
  g3773: {type: gain, k: 1.0001}
  g3774: {type: gain, k: 1.0001}
  g3775: {type: gain, k: 1.0001}
  g3776: {type: gain, k: 1.0001}
  g3777: {type: gain, k: 1.0001}
  g3778: {type: gain, k: 1.0001}
  g3779: {type: gain, k: 1.0001}
  g3780: {type: gain, k: 1.0001}
  g3781: {type: gain, k: 1.0001}
  g3782: {type: gain, k: 1.0001}
  g3783: {type: gain, k: 1.0001}
  g3784: {type: gain, k: 1.0001}
  g3785: {type: gain, k: 1.0001}
  g3786: {type: gain, k: 1.0001}
  g3787: {type: gain, k: 1.0001}
  g3788: {type: gain, k: 1.0001}
  g3789: {type: gain, k: 1.0001}
  g3790: {type: gain, k: 1.0001}
  g3791: {type: gain, k: 1.0001}
  g3792: {type: gain, k: 1.0001}
  g3793: {type: gain, k: 1.0001}
  g3794: {type: gain, k: 1.0001}
  g3795: {type: gain, k: 1.0001}
  g3796: {type: gain, k: 1.0001}
  g3797: {type: gain, k: 1.0001}
  g3798: {type: gain, k: 1.0001}
  g3799: {type: gain, k: 1.0001}
  g3800: {type: gain, k: 1.0001}
  g3801: {type: gain, k: 1.0001}
  g3802: {type: gain, k: 1.0001}
  g3803: {type: gain, k: 1.0001}
  g3804: {type: gain, k: 1.0001}
  g3805: {type: gain, k: 1.0001}
  g3806: {type: gain, k: 1.0001}
  g3807: {type: gain, k: 1.0001}
  g3808: {type: gain, k: 1.0001}
  g3809: {type: gain, k: 1.0001}
  g3810: {type: gain, k: 1.0001}
  g3811: {type: gain, k: 1.0001}
  g3812: {type: gain, k: 1.0001}
  g3813: {type: gain, k: 1.0001}
  g3814: {type: gain, k: 1.0001}
  g3815: {type: gain, k: 1.0001}
  g3816: {type: gain, k: 1.0001}
  g3817: {type: gain, k: 1.0001}
  g3818: {type: gain, k: 1.0001}
  g3819: {type: gain, k: 1.0001}
  g3820: {type: gain, k: 1.0001}
  g3821: {type: gain, k: 1.0001}
  g3822: {type: gain, k: 1.0001}
  g3823: {type: gain, k: 1.0001}
  g3824: {type: gain, k: 1.0001}
  g3825: {type: gain, k: 1.0001}
  g3826: {type: gain, k: 1.0001}
  g3827: {type: gain, k: 1.0001}
  g3828: {type: gain, k: 1.0001}
  g3829: {type: gain, k: 1.0001}
  g3830: {type: gain, k: 1.0001}
  g3831: {type: gain, k: 1.0001}
  g3832: {type: gain, k: 1.0001}
  g3833: {type: gain, k: 1.0001}
  g3834: {type: gain, k: 1.0001}
  g3835: {type: gain, k: 1.0001}
  g3836: {type: gain, k: 1.0001}
  g3837: {type: gain, k: 1.0001}
  g3838: {type: gain, k: 1.0001}
  g3839: {type: gain, k: 1.0001}
  g3840: {type: gain, k: 1.0001}
  g3841: {type: gain, k: 1.0001}
  g3842: {type: gain, k: 1.0001}
  g3843: {type: gain, k: 1.0001}
  g3844: {type: gain, k: 1.0001}
  g3845: {type: gain, k: 1.0001}
  g3846: {type: gain, k: 1.0001}
  g3847: {type: gain, k: 1.0001}
  g3848: {type: gain, k: 1.0001}
  g3849: {type: gain, k: 1.0001}
  g3850: {type: gain, k: 1.0001}
  g3851: {type: gain, k: 1.0001}
  g3852: {type: gain, k: 1.0001}
  g3853: {type: gain, k: 1.0001}
  g3854: {type: gain, k: 1.0001}
  g3855: {type: gain, k: 1.0001}
  g3856: {type: gain, k: 1.0001}
  g3857: {type: gain, k: 1.0001}
  g3858: {type: gain, k: 1.0001}
  g3859: {type: gain, k: 1.0001}
  g3860: {type: gain, k: 1.0001}
  g3861: {type: gain, k: 1.0001}
  g3862: {type: gain, k: 1.0001}
  g3863: {type: gain, k: 1.0001}
  g3864: {type: gain, k: 1.0001}
  g3865: {type: gain, k: 1.0001}
  g3866: {type: gain, k: 1.0001}
  g3867: {type: gain, k: 1.0001}
  g3868: {type: gain, k: 1.0001}
  g3869: {type: gain, k: 1.0001}
  g3870: {type: gain, k: 1.0001}
  g3871: {type: gain, k: 1.0001}
  g3872: {type: gain, k: 1.0001}
  g3873: {type: gain, k: 1.0001}
  g3874: {type: gain, k: 1.0001}
  g3875: {type: gain, k: 1.0001}
  g3876: {type: gain, k: 1.0001}
  g3877: {type: gain, k: 1.0001}
  g3878: {type: gain, k: 1.0001}
  g3879: {type: gain, k: 1.0001}
  g3880: {type: gain, k: 1.0001}
  g3881: {type: gain, k: 1.0001}
  g3882: {type: gain, k: 1.0001}
  g3883: {type: gain, k: 1.0001}
  g3884: {type: gain, k: 1.0001}
  g3885: {type: gain, k: 1.0001}
  g3886: {type: gain, k: 1.0001}
  g3887: {type: gain, k: 1.0001}
  g3888: {type: gain, k: 1.0001}
  g3889: {type: gain, k: 1.0001}
  g3890: {type: gain, k: 1.0001}
  g3891: {type: gain, k: 1.0001}
  g3892: {type: gain, k: 1.0001}
  g3893: {type: gain, k: 1.0001}
  g3894: {type: gain, k: 1.0001}
  g3895: {type: gain, k: 1.0001}
  g3896: {type: gain, k: 1.0001}
  g3897: {type: gain, k: 1.0001}
  g3898: {type: gain, k: 1.0001}
  g3899: {type: gain, k: 1.0001}
  g3900: {type: gain, k: 1.0001}
  g3901: {type: gain, k: 1.0001}
  g3902: {type: gain, k: 1.0001}
  g3903: {type: gain, k: 1.0001}
  g3904: {type: gain, k: 1.0001}
  g3905: {type: gain, k: 1.0001}
  g3906: {type: gain, k: 1.0001}
  g3907: {type: gain, k: 1.0001}
  g3908: {type: gain, k: 1.0001}
  g3909: {type: gain, k: 1.0001}
  g3910: {type: gain, k: 1.0001}
  g3911: {type: gain, k: 1.0001}
  g3912: {type: gain, k: 1.0001}
  g3913: {type: gain, k: 1.0001}
  g3914: {type: gain, k: 1.0001}
  g3915: {type: gain, k: 1.0001}
  g3916: {type: gain, k: 1.0001}
  g3917: {type: gain, k: 1.0001}
  g3918: {type: gain, k: 1.0001}
  g3919: {type: gain, k: 1.0001}
  g3920: {type: gain, k: 1.0001}
  g3921: {type: gain, k: 1.0001}
  g3922: {type: gain, k: 1.0001}
  g3923: {type: gain, k: 1.0001}
  g3924: {type: gain, k: 1.0001}
  g3925: {type: gain, k: 1.0001}
  g3926: {type: gain, k: 1.0001}
  g3927: {type: gain, k: 1.0001}
  g3928: {type: gain, k: 1.0001}
  g3929: {type: gain, k: 1.0001}
  g3930: {type: gain, k: 1.0001}
  g3931: {type: gain, k: 1.0001}
  g3932: {type: gain, k: 1.0001}
  g3933: {type: gain, k: 1.0001}
  g3934: {type: gain, k: 1.0001}
  g3935: {type: gain, k: 1.0001}
  g3936: {type: gain, k: 1.0001}
  g3937: {type: gain, k: 1.0001}
  g3938: {type: gain, k: 1.0001}
  g3939: {type: gain, k: 1.0001}
  g3940: {type: gain, k: 1.0001}
  g3941: {type: gain, k: 1.0001}
  g3942: {type: gain, k: 1.0001}
  g3943: {type: gain, k: 1.0001}
  g3944: {type: gain, k: 1.0001}
  g3945: {type: gain, k: 1.0001}
  g3946: {type: gain, k: 1.0001}
  g3947: {type: gain, k: 1.0001}
  g3948: {type: gain, k: 1.0001}
  g3949: {type: gain, k: 1.0001}
  g3950: {type: gain, k: 1.0001}
  g3951: {type: gain, k: 1.0001}
  g3952: {type: gain, k: 1.0001}
  g3953: {type: gain, k: 1.0001}
  g3954: {type: gain, k: 1.0001}
  g3955: {type: gain, k: 1.0001}
  g3956: {type: gain, k: 1.0001}
  g3957: {type: gain, k: 1.0001}
  g3958: {type: gain, k: 1.0001}
  g3959: {type: gain, k: 1.0001}
  g3960: {type: gain, k: 1.0001}
  g3961: {type: gain, k: 1.0001}
  g3962: {type: gain, k: 1.0001}
  g3963: {type: gain, k: 1.0001}
  g3964: {type: gain, k: 1.0001}
  g3965: {type: gain, k: 1.0001}
  g3966: {type: gain, k: 1.0001}
  g3967: {type: gain, k: 1.0001}
  g3968: {type: gain, k: 1.0001}
  g3969: {type: gain, k: 1.0001}
  g3970: {type: gain, k: 1.0001}
  g3971: {type: gain, k: 1.0001}
  g3972: {type: gain, k: 1.0001}
  g3973: {type: gain, k: 1.0001}
  g3974: {type: gain, k: 1.0001}
  g3975: {type: gain, k: 1.0001}
  g3976: {type: gain, k: 1.0001}
  g3977: {type: gain, k: 1.0001}
  g3978: {type: gain, k: 1.0001}
  g3979: {type: gain, k: 1.0001}
  g3980: {type: gain, k: 1.0001}
  g3981: {type: gain, k: 1.0001}
  g3982: {type: gain, k: 1.0001}
  g3983: {type: gain, k: 1.0001}
  g3984: {type: gain, k: 1.0001}
  g3985: {type: gain, k: 1.0001}
  g3986: {type: gain, k: 1.0001}
  g3987: {type: gain, k: 1.0001}
  g3988: {type: gain, k: 1.0001}
  g3989: {type: gain, k: 1.0001}
  g3990: {type: gain, k: 1.0001}
  g3991: {type: gain, k: 1.0001}
  g3992: {type: gain, k: 1.0001}
  g3993: {type: gain, k: 1.0001}
  g3994: {type: gain, k: 1.0001}
  g3995: {type: gain, k: 1.0001}
  g3996: {type: gain, k: 1.0001}
  g3997: {type: gain, k: 1.0001}
  lag: {type: transfer_fcn, num: [1.0], den: [1.0, 1.0]}
wires:
  - src.y -> g0.u
  - g0.y -> g1.u
  - g1.y -> g2.u
  - g2.y -> g3.u
  - g3.y -> g4.u
  - g4.y -> g5.u
  - g5.y -> g6.u
  - g6.y -> g7.u
  - g7.y -> g8.u
  - g8.y -> g9.u
  - g9.y -> g10.u
  - g10.y -> g11.u
  - g11.y -> g12.u
  - g12.y -> g13.u
  - g13.y -> g14.u
  - g14.y -> g15.u
  - g15.y -> g16.u
  - g16.y -> g17.u
  - g17.y -> g18.u
  - g18.y -> g19.u
  - g19.y -> g20.u
  - g20.y -> g21.u
  - g21.y -> g22.u
  - g22.y -> g23.u
  - g23.y -> g24.u
  - g24.y -> g25.u
  - g25.y -> g26.u
  - g26.y -> g27.u
  - g27.y -> g28.u
  - g28.y -> g29.u
  - g29.y -> g30.u
  - g30.y -> g31.u
  - g31.y -> g32.u
  - g32.y -> g33.u
  - g33.y -> g34.u
  - g34.y -> g35.u
  - g35.y -> g36.u
  - g36.y -> g37.u
  - g37.y -> g38.u
  - g38.y -> g39.u
  - g39.y -> g40.u
  - g40.y -> g41.u
  - g41.y -> g42.u
  - g42.y -> g43.u
  - g43.y -> g44.u
  - g44.y -> g45.u
  - g45.y -> g46.u
  - g46.y -> g47.u
  - g47.y -> g48.u
  - g48.y -> g49.u
  - g49.y -> g50.u
  - g50.y -> g51.u
  - g51.y -> g52.u
  - g52.y -> g53.u
  - g53.y -> g54.u
  - g54.y -> g55.u
  - g55.y -> g56.u
  - g56.y -> g57.u
  - g57.y -> g58.u
  - g58.y -> g59.u
  - g59.y -> g60.u
  - g60.y -> g61.u
  - g61.y -> g62.u
  - g62.y -> g63.u
  - g63.y -> g64.u
  - g64.y -> g65.u
  - g65.y -> g66.u
  - g66.y -> g67.u
  - g67.y -> g68.u
  - g68.y -> g69.u
  - g69.y -> g70.u
  - g70.y -> g71.u
  - g71.y -> g72.u
  - g72.y -> g73.u
  - g73.y -> g74.u
  - g74.y -> g75.u
  - g75.y -> g76.u
  - g76.y -> g77.u
  - g77.y -> g78.u
  - g78.y -> g79.u
  - g79.y -> g80.u
  - g80.y -> g81.u
  - g81.y -> g82.u
  - g82.y -> g83.u
  - g83.y -> g84.u
  - g84.y -> g85.u
  - g85.y -> g86.u
  - g86.y -> g87.u
  - g87.y -> g88.u
  - g88.y -> g89.u
  - g89.y -> g90.u
  - g90.y -> g91.u
  - g91.y -> g92.u
  - g92.y -> g93.u
  - g93.y -> g94.u
  - g94.y -> g95.u
  - g95.y -> g96.u
  - g96.y -> g97.u
  - g97.y -> g98.u
  - g98.y -> g99.u
  - g99.y -> g100.u
  - g100.y -> g101.u
  - g101.y -> g102.u
  - g102.y -> g103.u
  - g103.y -> g104.u
  - g104.y -> g105.u
  - g105.y -> g106.u
  - g106.y -> g107.u
  - g107.y -> g108.u
  - g108.y -> g109.u
  - g109.y -> g110.u
  - g110.y -> g111.u
  - g111.y -> g112.u
  - g112.y -> g113.u
  - g113.y -> g114.u
  - g114.y -> g115.u
  - g115.y -> g116.u
  - g116.y -> g117.u
  - g117.y -> g118.u
  - g118.y -> g119.u
  - g119.y -> g120.u
  - g120.y -> g121.u
  - g121.y -> g122.u
  - g122.y -> g123.u
  - g123.y -> g124.u
  - g124.y -> g125.u
  - g125.y -> g126.u
  - g126.y -> g127.u
  - g127.y -> g128.u
  - g128.y -> g129.u
  - g129.y -> g130.u
  - g130.y -> g131.u
  - g131.y -> g132.u
  - g132.y -> g133.u
  - g133.y -> g134.u
  - g134.y -> g135.u
  - g135.y -> g136.u
  - g136.y -> g137.u
  - g137.y -> g138.u
  - g138.y -> g139.u
  - g139.y -> g140.u
  - g140.y -> g141.u
  - g141.y -> g142.u
  - g142.y -> g143.u
  - g143.y -> g144.u
  - g144.y -> g145.u
  - g145.y -> g146.u
  - g146.y -> g147.u
  - g147.y -> g148.u
  - g148.y -> g149.u
  - g149.y -> g150.u
  - g150.y -> g151.u
  - g151.y -> g152.u
  - g152.y -> g153.u
  - g153.y -> g154.u
  - g154.y -> g155.u
  - g155.y -> g156.u
  - g156.y -> g157.u
  - g157.y -> g158.u
  - g158.y -> g159.u
  - g159.y -> g160.u
  - g160.y -> g161.u
  - g161.y -> g162.u
  - g162.y -> g163.u
  - g163.y -> g164.u
  - g164.y -> g165.u
  - g165.y -> g166.u
  - g166.y -> g167.u
  - g167.y -> g168.u
  - g168.y -> g169.u
  - g169.y -> g170.u
  - g170.y -> g171.u
  - g171.y -> g172.u
  - g172.y -> g173.u
  - g173.y -> g174.u
  - g174.y -> g175.u
  - g175.y -> g176.u
  - g176.y -> g177.u
  - g177.y -> g178.u
  - g178.y -> g179.u
  - g179.y -> g180.u
  - g180.y -> g181.u
  - g181.y -> g182.u
  - g182.y -> g183.u
  - g183.y -> g184.u
  - g184.y -> g185.u
  - g185.y -> g186.u
  - g186.y -> g187.u
  - g187.y -> g188.u
  - g188.y -> g189.u
  - g189.y -> g190.u
  - g190.y -> g191.u
  - g191.y -> g192.u
  - g192.y -> g193.u
  - g193.y -> g194.u
  - g194.y -> g195.u
  - g195.y -> g196.u
  - g196.y -> g197.u
  - g197.y -> g198.u
  - g198.y -> g199.u
  - g199.y -> g200.u
  - g200.y -> g201.u
  - g201.y -> g202.u
  - g202.y -> g203.u
  - g203.y -> g204.u
  - g204.y -> g205.u
  - g205.y -> g206.u
  - g206.y -> g207.u
  - g207.y -> g208.u
  - g208.y -> g209.u
  - g209.y -> g210.u
  - g210.y -> g211.u
  - g211.y -> g212.u
  - g212.y -> g213.u
  - g213.y -> g214.u
  - g214.y -> g215.u
  - g215.y -> g216.u
  - g216.y -> g217.u
  - g217.y -> g218.u
  - g218.y -> g219.u
  - g219.y -> g220.u
  - g220.y -> g221.u
  - g221.y -> g222.u
  - g222.y -> g223.u
  - g223.y -> g224.u
  - g224.y -> g225.u
  - g225.y -> g226.u
  - g226.y -> g227.u
  - g227.y -> g228.u
  - g228.y -> g229.u
  - g229.y -> g230.u
  - g230.y -> g231.u
  - g231.y -> g232.u
  - g232.y -> g233.u
  - g233.y -> g234.u
  - g234.y -> g235.u
  - g235.y -> g236.u
  - g236.y -> g237.u
  - g237.y -> g238.u
  - g238.y -> g239.u
  - g239.y -> g240.u
  - g240.y -> g241.u
  - g241.y -> g242.u
  - g242.y -> g243.u
  - g243.y -> g244.u
  - g244.y -> g245.u
  - g245.y -> g246.u
  - g246.y -> g247.u
  - g247.y -> g248.u
  - g248.y -> g249.u
  - g249.y -> g250.u
  - g250.y -> g251.u
  - g251.y -> g252.u
  - g252.y -> g253.u
  - g253.y -> g254.u
  - g254.y -> g255.u
  - g255.y -> g256.u
  - g256.y -> g257.u
  - g257.y -> g258.u
  - g258.y -> g259.u
  - g259.y -> g260.u
  - g260.y -> g261.u
  - g261.y -> g262.u
  - g262.y -> g263.u
  - g263.y -> g264.u
  - g264.y -> g265.u
  - g265.y -> g266.u
  - g266.y -> g267.u
  - g267.y -> g268.u
  - g268.y -> g269.u
  - g269.y -> g270.u
  - g270.y -> g271.u
  - g271.y -> g272.u
  - g272.y -> g273.u
  - g273.y -> g274.u
  - g274.y -> g275.u
  - g275.y -> g276.u
  - g276.y -> g277.u
  - g277.y -> g278.u
  - g278.y -> g279.u
  - g279.y -> g280.u
  - g280.y -> g281.u
  - g281.y -> g282.u
  - g282.y -> g283.u
  - g283.y -> g284.u
  - g284.y -> g285.u
  - g285.y -> g286.u
  - g286.y -> g287.u
  - g287.y -> g288.u
  - g288.y -> g289.u
  - g289.y -> g290.u
  - g290.y -> g291.u
  - g291.y -> g292.u
  - g292.y -> g293.u
  - g293.y -> g294.u
  - g294.y -> g295.u
  - g295.y -> g296.u
  - g296.y -> g297.u
  - g297.y -> g298.u
  - g298.y -> g299.u
  - g299.y -> g300.u
  - g300.y -> g301.u
  - g301.y -> g302.u
  - g302.y -> g303.u
  - g303.y -> g304.u
  - g304.y -> g305.u
  - g305.y -> g306.u
  - g306.y -> g307.u
  - g307.y -> g308.u
  - g308.y -> g309.u
  - g309.y -> g310.u
  - g310.y -> g311.u
  - g311.y -> g312.u
  - g312.y -> g313.u
  - g313.y -> g314.u
  - g314.y -> g315.u
  - g315.y -> g316.u
  - g316.y -> g317.u
  - g317.y -> g318.u
  - g318.y -> g319.u
  - g319.y -> g320.u
  - g320.y -> g321.u
  - g321.y -> g322.u
  - g322.y -> g323.u
  - g323.y -> g324.u
  - g324.y -> g325.u
  - g325.y -> g326.u
  - g326.y -> g327.u
  - g327.y -> g328.u
  - g328.y -> g329.u
  - g329.y -> g330.u
  - g330.y -> g331.u
  - g331.y -> g332.u
  - g332.y -> g333.u
  - g333.y -> g334.u
  - g334.y -> g335.u
  - g335.y -> g336.u
  - g336.y -> g337.u
  - g337.y -> g338.u
  - g338.y -> g339.u
  - g339.y -> g340.u
  - g340.y -> g341.u
  - g341.y -> g342.u
  - g342.y -> g343.u
  - g343.y -> g344.u
  - g344.y -> g345.u
  - g345.y -> g346.u
  - g346.y -> g347.u
  - g347.y -> g348.u
  - g348.y -> g349.u
  - g349.y -> g350.u
  - g350.y -> g351.u
  - g351.y -> g352.u
  - g352.y -> g353.u
  - g353.y -> g354.u
  - g354.y -> g355.u
  - g355.y -> g356.u
  - g356.y -> g357.u
  - g357.y -> g358.u
  - g358.y -> g359.u
  - g359.y -> g360.u
  - g360.y -> g361.u
  - g361.y -> g362.u
  - g362.y -> g363.u
  - g363.y -> g364.u
  - g364.y -> g365.u
  - g365.y -> g366.u
  - g366.y -> g367.u
  - g367.y -> g368.u
  - g368.y -> g369.u
  - g369.y -> g370.u
  - g370.y -> g371.u
  - g371.y -> g372.u
  - g372.y -> g373.u
  - g373.y -> g374.u
  - g374.y -> g375.u
  - g375.y -> g376.u
  - g376.y -> g377.u
  - g377.y -> g378.u
  - g378.y -> g379.u
  - g379.y -> g380.u
  - g380.y -> g381.u
  - g381.y -> g382.u
  - g382.y -> g383.u
  - g383.y -> g384.u
  - g384.y -> g385.u
  - g385.y -> g386.u
  - g386.y -> g387.u
  - g387.y -> g388.u
  - g388.y -> g389.u
  - g389.y -> g390.u
  - g390.y -> g391.u
  - g391.y -> g392.u
  - g392.y -> g393.u
  - g393.y -> g394.u
  - g394.y -> g395.u
  - g395.y -> g396.u
  - g396.y -> g397.u
  - g397.y -> g398.u
  - g398.y -> g399.u
  - g399.y -> g400.u
  - g400.y -> g401.u
  - g401.y -> g402.u
  - g402.y -> g403.u
  - g403.y -> g404.u
  - g404.y -> g405.u
  - g405.y -> g406.u
  - g406.y -> g407.u
  - g407.y -> g408.u
  - g408.y -> g409.u
  - g409.y -> g410.u
  - g410.y -> g411.u
  - g411.y -> g412.u
  - g412.y -> g413.u
  - g413.y -> g414.u
  - g414.y -> g415.u
  - g415.y -> g416.u
  - g416.y -> g417.u
  - g417.y -> g418.u
  - g418.y -> g419.u
  - g419.y -> g420.u
  - g420.y -> g421.u
  - g421.y -> g422.u
  - g422.y -> g423.u
  - g423.y -> g424.u
  - g424.y -> g425.u
  - g425.y -> g426.u
  - g426.y -> g427.u
  - g427.y -> g428.u
  - g428.y -> g429.u
  - g429.y -> g430.u
  - g430.y -> g431.u
  - g431.y -> g432.u
  - g432.y -> g433.u
  - g433.y -> g434.u
  - g434.y -> g435.u
  - g435.y -> g436.u
  - g436.y -> g437.u
  - g437.y -> g438.u
  - g438.y -> g439.u
  - g439.y -> g440.u
  - g440.y -> g441.u
  - g441.y -> g442.u
  - g442.y -> g443.u
  - g443.y -> g444.u
  - g444.y -> g445.u
  - g445.y -> g446.u
  - g446.y -> g447.u
  - g447.y -> g448.u
  - g448.y -> g449.u
  - g449.y -> g450.u
  - g450.y -> g451.u
  - g451.y -> g452.u
  - g452.y -> g453.u
  - g453.y -> g454.u
  - g454.y -> g455.u
  - g455.y -> g456.u
  - g456.y -> g457.u
  - g457.y -> g458.u
  - g458.y -> g459.u
  - g459.y -> g460.u
  - g460.y -> g461.u
  - g461.y -> g462.u
  - g462.y -> g463.u
  - g463.y -> g464.u
  - g464.y -> g465.u
  - g465.y -> g466.u
  - g466.y -> g467.u
  - g467.y -> g468.u
  - g468.y -> g469.u
  - g469.y -> g470.u
  - g470.y -> g471.u
  - g471.y -> g472.u
  - g472.y -> g473.u
  - g473.y -> g474.u
  - g474.y -> g475.u
  - g475.y -> g476.u
  - g476.y -> g477.u
  - g477.y -> g478.u
  - g478.y -> g479.u
  - g479.y -> g480.u
  - g480.y -> g481.u
  - g481.y -> g482.u
  - g482.y -> g483.u
  - g483.y -> g484.u
  - g484.y -> g485.u
  - g485.y -> g486.u
  - g486.y -> g487.u
  - g487.y -> g488.u
  - g488.y -> g489.u
  - g489.y -> g490.u
  - g490.y -> g491.u
  - g491.y -> g492.u
  - g492.y -> g493.u
  - g493.y -> g494.u
  - g494.y -> g495.u
  - g495.y -> g496.u
  - g496.y -> g497.u
  - g497.y -> g498.u
  - g498.y -> g499.u
  - g499.y -> g500.u
  - g500.y -> g501.u
  - g501.y -> g502.u
  - g502.y -> g503.u
  - g503.y -> g504.u
  - g504.y -> g505.u
  - g505.y -> g506.u
  - g506.y -> g507.u
  - g507.y -> g508.u
  - g508.y -> g509.u
  - g509.y -> g510.u
  - g510.y -> g511.u
  - g511.y -> g512.u
  - g512.y -> g513.u
  - g513.y -> g514.u
  - g514.y -> g515.u
  - g515.y -> g516.u
  - g516.y -> g517.u
  - g517.y -> g518.u
  - g518.y -> g519.u
  - g519.y -> g520.u
  - g520.y -> g521.u
  - g521.y -> g522.u
  - g522.y -> g523.u
  - g523.y -> g524.u
  - g524.y -> g525.u
  - g525.y -> g526.u
  - g526.y -> g527.u
  - g527.y -> g528.u
  - g528.y -> g529.u
  - g529.y -> g530.u
  - g530.y -> g531.u
  - g531.y -> g532.u
  - g532.y -> g533.u
  - g533.y -> g534.u
  - g534.y -> g535.u
  - g535.y -> g536.u
  - g536.y -> g537.u
  - g537.y -> g538.u
  - g538.y -> g539.u
  - g539.y -> g540.u
  - g540.y -> g541.u
  - g541.y -> g542.u
  - g542.y -> g543.u
  - g543.y -> g544.u
  - g544.y -> g545.u
  - g545.y -> g546.u
  - g546.y -> g547.u
  - g547.y -> g548.u
  - g548.y -> g549.u
  - g549.y -> g550.u
  - g550.y -> g551.u
  - g551.y -> g552.u
  - g552.y -> g553.u
  - g553.y -> g554.u
  - g554.y -> g555.u
  - g555.y -> g556.u
  - g556.y -> g557.u
  - g557.y -> g558.u
  - g558.y -> g559.u
  - g559.y -> g560.u
  - g560.y -> g561.u
  - g561.y -> g562.u
  - g562.y -> g563.u
  - g563.y -> g564.u
  - g564.y -> g565.u
  - g565.y -> g566.u
  - g566.y -> g567.u
  - g567.y -> g568.u
  - g568.y -> g569.u
  - g569.y -> g570.u
  - g570.y -> g571.u
  - g571.y -> g572.u
  - g572.y -> g573.u
  - g573.y -> g574.u
  - g574.y -> g575.u
  - g575.y -> g576.u
  - g576.y -> g577.u
  - g577.y -> g578.u
  - g578.y -> g579.u
  - g579.y -> g580.u
  - g580.y -> g581.u
  - g581.y -> g582.u
  - g582.y -> g583.u
  - g583.y -> g584.u
  - g584.y -> g585.u
  - g585.y -> g586.u
  - g586.y -> g587.u
  - g587.y -> g588.u
  - g588.y -> g589.u
  - g589.y -> g590.u
  - g590.y -> g591.u
  - g591.y -> g592.u
  - g592.y -> g593.u
  - g593.y -> g594.u
  - g594.y -> g595.u
  - g595.y -> g596.u
  - g596.y -> g597.u
  - g597.y -> g598.u
  - g598.y -> g599.u
  - g599.y -> g600.u
  - g600.y -> g601.u
  - g601.y -> g602.u
  - g602.y -> g603.u
  - g603.y -> g604.u
  - g604.y -> g605.u
  - g605.y -> g606.u
  - g606.y -> g607.u
  - g607.y -> g608.u
  - g608.y -> g609.u
  - g609.y -> g610.u
  - g610.y -> g611.u
  - g611.y -> g612.u
  - g612.y -> g613.u
  - g613.y -> g614.u
  - g614.y -> g615.u
  - g615.y -> g616.u
  - g616.y -> g617.u
  - g617.y -> g618.u
  - g618.y -> g619.u
  - g619.y -> g620.u
  - g620.y -> g621.u
  - g621.y -> g622.u
  - g622.y -> g623.u
  - g623.y -> g624.u
  - g624.y -> g625.u
  - g625.y -> g626.u
  - g626.y -> g627.u
  - g627.y -> g628.u
  - g628.y -> g629.u
  - g629.y -> g630.u
  - g630.y -> g631.u
  - g631.y -> g632.u
  - g632.y -> g633.u
  - g633.y -> g634.u
  - g634.y -> g635.u
  - g635.y -> g636.u
  - g636.y -> g637.u
  - g637.y -> g638.u
  - g638.y -> g639.u
  - g639.y -> g640.u
  - g640.y -> g641.u
  - g641.y -> g642.u
  - g642.y -> g643.u
  - g643.y -> g644.u
  - g644.y -> g645.u
  - g645.y -> g646.u
  - g646.y -> g647.u
  - g647.y -> g648.u
  - g648.y -> g649.u
  - g649.y -> g650.u
  - g650.y -> g651.u
  - g651.y -> g652.u
  - g652.y -> g653.u
  - g653.y -> g654.u
  - g654.y -> g655.u
  - g655.y -> g656.u
  - g656.y -> g657.u
  - g657.y -> g658.u
  - g658.y -> g659.u
  - g659.y -> g660.u
  - g660.y -> g661.u
  - g661.y -> g662.u
  - g662.y -> g663.u
  - g663.y -> g664.u
  - g664.y -> g665.u
  - g665.y -> g666.u
  - g666.y -> g667.u
  - g667.y -> g668.u
  - g668.y -> g669.u
  - g669.y -> g670.u
  - g670.y -> g671.u
  - g671.y -> g672.u
  - g672.y -> g673.u
  - g673.y -> g674.u
  - g674.y -> g675.u
  - g675.y -> g676.u
  - g676.y -> g677.u
  - g677.y -> g678.u
  - g678.y -> g679.u
  - g679.y -> g680.u
  - g680.y -> g681.u
  - g681.y -> g682.u
  - g682.y -> g683.u
  - g683.y -> g684.u
  - g684.y -> g685.u
  - g685.y -> g686.u
  - g686.y -> g687.u
  - g687.y -> g688.u
  - g688.y -> g689.u
  - g689.y -> g690.u
  - g690.y -> g691.u
  - g691.y -> g692.u
  - g692.y -> g693.u
  - g693.y -> g694.u
  - g694.y -> g695.u
  - g695.y -> g696.u
  - g696.y -> g697.u
  - g697.y -> g698.u
  - g698.y -> g699.u
  - g699.y -> g700.u
  - g700.y -> g701.u
  - g701.y -> g702.u
  - g702.y -> g703.u
  - g703.y -> g704.u
  - g704.y -> g705.u
  - g705.y -> g706.u
  - g706.y -> g707.u
  - g707.y -> g708.u
  - g708.y -> g709.u
  - g709.y -> g710.u
  - g710.y -> g711.u
  - g711.y -> g712.u
  - g712.y -> g713.u
  - g713.y -> g714.u
  - g714.y -> g715.u
  - g715.y -> g716.u
  - g716.y -> g717.u
  - g717.y -> g718.u
  - g718.y -> g719.u
  - g719.y -> g720.u
  - g720.y -> g721.u
  - g721.y -> g722.u
  - g722.y -> g723.u
  - g723.y -> g724.u
  - g724.y -> g725.u
  - g725.y -> g726.u
  - g726.y -> g727.u
  - g727.y -> g728.u
  - g728.y -> g729.u
  - g729.y -> g730.u
  - g730.y -> g731.u
  - g731.y -> g732.u
  - g732.y -> g733.u
  - g733.y -> g734.u
  - g734.y -> g735.u
  - g735.y -> g736.u
  - g736.y -> g737.u
  - g737.y -> g738.u
  - g738.y -> g739.u
  - g739.y -> g740.u
  - g740.y -> g741.u
  - g741.y -> g742.u
  - g742.y -> g743.u
  - g743.y -> g744.u
  - g744.y -> g745.u
  - g745.y -> g746.u
  - g746.y -> g747.u
  - g747.y -> g748.u
  - g748.y -> g749.u
  - g749.y -> g750.u
  - g750.y -> g751.u
  - g751.y -> g752.u
  - g752.y -> g753.u
  - g753.y -> g754.u
  - g754.y -> g755.u
  - g755.y -> g756.u
  - g756.y -> g757.u
  - g757.y -> g758.u
  - g758.y -> g759.u
  - g759.y -> g760.u
  - g760.y -> g761.u
  - g761.y -> g762.u
  - g762.y -> g763.u
  - g763.y -> g764.u
  - g764.y -> g765.u
  - g765.y -> g766.u
  - g766.y -> g767.u
  - g767.y -> g768.u
  - g768.y -> g769.u
  - g769.y -> g770.u
  - g770.y -> g771.u
  - g771.y -> g772.u
  - g772.y -> g773.u
  - g773.y -> g774.u
  - g774.y -> g775.u
  - g775.y -> g776.u
  - g776.y -> g777.u
  - g777.y -> g778.u
  - g778.y -> g779.u
  - g779.y -> g780.u
  - g780.y -> g781.u
  - g781.y -> g782.u
  - g782.y -> g783.u
  - g783.y -> g784.u
  - g784.y -> g785.u
  - g785.y -> g786.u
  - g786.y -> g787.u
  - g787.y -> g788.u
  - g788.y -> g789.u
  - g789.y -> g790.u
  - g790.y -> g791.u
  - g791.y -> g792.u
  - g792.y -> g793.u
  - g793.y -> g794.u
  - g794.y -> g795.u
  - g795.y -> g796.u
  - g796.y -> g797.u
  - g797.y -> g798.u
  - g798.y -> g799.u
  - g799.y -> g800.u
  - g800.y -> g801.u
  - g801.y -> g802.u
  - g802.y -> g803.u
  - g803.y -> g804.u
  - g804.y -> g805.u
  - g805.y -> g806.u
  - g806.y -> g807.u
  - g807.y -> g808.u
  - g808.y -> g809.u
  - g809.y -> g810.u
  - g810.y -> g811.u
  - g811.y -> g812.u
  - g812.y -> g813.u
  - g813.y -> g814.u
  - g814.y -> g815.u
  - g815.y -> g816.u
  - g816.y -> g817.u
  - g817.y -> g818.u
  - g818.y -> g819.u
  - g819.y -> g820.u
  - g820.y -> g821.u
  - g821.y -> g822.u
  - g822.y -> g823.u
  - g823.y -> g824.u
  - g824.y -> g825.u
  - g825.y -> g826.u
  - g826.y -> g827.u
  - g827.y -> g828.u
  - g828.y -> g829.u
  - g829.y -> g830.u
  - g830.y -> g831.u
  - g831.y -> g832.u
  - g832.y -> g833.u
  - g833.y -> g834.u
  - g834.y -> g835.u
  - g835.y -> g836.u
  - g836.y -> g837.u
  - g837.y -> g838.u
  - g838.y -> g839.u
  - g839.y -> g840.u
  - g840.y -> g841.u
  - g841.y -> g842.u
  - g842.y -> g843.u
  - g843.y -> g844.u
  - g844.y -> g845.u
  - g845.y -> g846.u
  - g846.y -> g847.u
  - g847.y -> g848.u
  - g848.y -> g849.u
  - g849.y -> g850.u
  - g850.y -> g851.u
  - g851.y -> g852.u
  - g852.y -> g853.u
  - g853.y -> g854.u
  - g854.y -> g855.u
  - g855.y -> g856.u
  - g856.y -> g857.u
  - g857.y -> g858.u
  - g858.y -> g859.u
  - g859.y -> g860.u
  - g860.y -> g861.u
  - g861.y -> g862.u
  - g862.y -> g863.u
  - g863.y -> g864.u
  - g864.y -> g865.u
  - g865.y -> g866.u
  - g866.y -> g867.u
  - g867.y -> g868.u
  - g868.y -> g869.u
  - g869.y -> g870.u
  - g870.y -> g871.u
  - g871.y -> g872.u
  - g872.y -> g873.u
  - g873.y -> g874.u
  - g874.y -> g875.u
  - g875.y -> g876.u
  - g876.y -> g877.u
  - g877.y -> g878.u
  - g878.y -> g879.u
  - g879.y -> g880.u
  - g880.y -> g881.u
  - g881.y -> g882.u
  - g882.y -> g883.u
  - g883.y -> g884.u
  - g884.y -> g885.u
  - g885.y -> g886.u
  - g886.y -> g887.u
  - g887.y -> g888.u
  - g888.y -> g889.u
  - g889.y -> g890.u
  - g890.y -> g891.u
  - g891.y -> g892.u
  - g892.y -> g893.u
  - g893.y -> g894.u
  - g894.y -> g895.u
  - g895.y -> g896.u
  - g896.y -> g897.u
  - g897.y -> g898.u
  - g898.y -> g899.u
  - g899.y -> g900.u
  - g900.y -> g901.u
  - g901.y -> g902.u
  - g902.y -> g903.u
  - g903.y -> g904.u
  - g904.y -> g905.u
  - g905.y -> g906.u
  - g906.y -> g907.u
  - g907.y -> g908.u
  - g908.y -> g909.u
  - g909.y -> g910.u
  - g910.y -> g911.u
  - g911.y -> g912.u
  - g912.y -> g913.u
  - g913.y -> g914.u
  - g914.y -> g915.u
  - g915.y -> g916.u
  - g916.y -> g917.u
  - g917.y -> g918.u
  - g918.y -> g919.u
  - g919.y -> g920.u
  - g920.y -> g921.u
  - g921.y -> g922.u
  - g922.y -> g923.u
  - g923.y -> g924.u
  - g924.y -> g925.u
  - g925.y -> g926.u
  - g926.y -> g927.u
  - g927.y -> g928.u
  - g928.y -> g929.u
  - g929.y -> g930.u
  - g930.y -> g931.u
  - g931.y -> g932.u
  - g932.y -> g933.u
  - g933.y -> g934.u
  - g934.y -> g935.u
  - g935.y -> g936.u
  - g936.y -> g937.u
  - g937.y -> g938.u
  - g938.y -> g939.u
  - g939.y -> g940.u
  - g940.y -> g941.u
  - g941.y -> g942.u
  - g942.y -> g943.u
  - g943.y -> g944.u
  - g944.y -> g945.u
  - g945.y -> g946.u
  - g946.y -> g947.u
  - g947.y -> g948.u
  - g948.y -> g949.u
  - g949.y -> g950.u
  - g950.y -> g951.u
  - g951.y -> g952.u
  - g952.y -> g953.u
  - g953.y -> g954.u
  - g954.y -> g955.u
  - g955.y -> g956.u
  - g956.y -> g957.u
  - g957.y -> g958.u
  - g958.y -> g959.u
  - g959.y -> g960.u
  - g960.y -> g961.u
  - g961.y -> g962.u
  - g962.y -> g963.u
  - g963.y -> g964.u
  - g964.y -> g965.u
  - g965.y -> g966.u
  - g966.y -> g967.u
  - g967.y -> g968.u
  - g968.y -> g969.u
  - g969.y -> g970.u
  - g970.y -> g971.u
  - g971.y -> g972.u
  - g972.y -> g973.u
  - g973.y -> g974.u
  - g974.y -> g975.u
  - g975.y -> g976.u
  - g976.y -> g977.u
  - g977.y -> g978.u
  - g978.y -> g979.u
  - g979.y -> g980.u
  - g980.y -> g981.u
  - g981.y -> g982.u
  - g982.y -> g983.u
  - g983.y -> g984.u
  - g984.y -> g985.u
  - g985.y -> g986.u
  - g986.y -> g987.u
  - g987.y -> g988.u
  - g988.y -> g989.u
  - g989.y -> g990.u
  - g990.y -> g991.u
  - g991.y -> g992.u
  - g992.y -> g993.u
  - g993.y -> g994.u
  - g994.y -> g995.u
  - g995.y -> g996.u
  - g996.y -> g997.u
  - g997.y -> g998.u
  - g998.y -> g999.u
  - g999.y -> g1000.u
  - g1000.y -> g1001.u
  - g1001.y -> g1002.u
  - g1002.y -> g1003.u
  - g1003.y -> g1004.u
  - g1004.y -> g1005.u
  - g1005.y -> g1006.u
  - g1006.y -> g1007.u
  - g1007.y -> g1008.u
  - g1008.y -> g1009.u
  - g1009.y -> g1010.u
  - g1010.y -> g1011.u
  - g1011.y -> g1012.u
  - g1012.y -> g1013.u
  - g1013.y -> g1014.u
  - g1014.y -> g1015.u
  - g1015.y -> g1016.u
  - g1016.y -> g1017.u
  - g1017.y -> g1018.u
  - g1018.y -> g1019.u
  - g1019.y -> g1020.u
  - g1020.y -> g1021.u
  - g1021.y -> g1022.u
  - g1022.y -> g1023.u
  - g1023.y -> g1024.u
  - g1024.y -> g1025.u
  - g1025.y -> g1026.u
  - g1026.y -> g1027.u
  - g1027.y -> g1028.u
  - g1028.y -> g1029.u
  - g1029.y -> g1030.u
  - g1030.y -> g1031.u
  - g1031.y -> g1032.u
  - g1032.y -> g1033.u
  - g1033.y -> g1034.u
  - g1034.y -> g1035.u
  - g1035.y -> g1036.u
  - g1036.y -> g1037.u
  - g1037.y -> g1038.u
  - g1038.y -> g1039.u
  - g1039.y -> g1040.u
  - g1040.y -> g1041.u
  - g1041.y -> g1042.u
  - g1042.y -> g1043.u
  - g1043.y -> g1044.u
  - g1044.y -> g1045.u
  - g1045.y -> g1046.u
  - g1046.y -> g1047.u
  - g1047.y -> g1048.u
  - g1048.y -> g1049.u
  - g1049.y -> g1050.u
  - g1050.y -> g1051.u
  - g1051.y -> g1052.u
  - g1052.y -> g1053.u
  - g1053.y -> g1054.u
  - g1054.y -> g1055.u
  - g1055.y -> g1056.u
  - g1056.y -> g1057.u
  - g1057.y -> g1058.u
  - g1058.y -> g1059.u
  - g1059.y -> g1060.u
  - g1060.y -> g1061.u
  - g1061.y -> g1062.u
  - g1062.y -> g1063.u
  - g1063.y -> g1064.u
  - g1064.y -> g1065.u
  - g1065.y -> g1066.u
  - g1066.y -> g1067.u
  - g1067.y -> g1068.u
  - g1068.y -> g1069.u
  - g1069.y -> g1070.u
  - g1070.y -> g1071.u
  - g1071.y -> g1072.u
  - g1072.y -> g1073.u
  - g1073.y -> g1074.u
  - g1074.y -> g1075.u
  - g1075.y -> g1076.u
  - g1076.y -> g1077.u
  - g1077.y -> g1078.u
  - g1078.y -> g1079.u
  - g1079.y -> g1080.u
  - g1080.y -> g1081.u
  - g1081.y -> g1082.u
  - g1082.y -> g1083.u
  - g1083.y -> g1084.u
  - g1084.y -> g1085.u
  - g1085.y -> g1086.u
  - g1086.y -> g1087.u
  - g1087.y -> g1088.u
  - g1088.y -> g1089.u
  - g1089.y -> g1090.u
  - g1090.y -> g1091.u
  - g1091.y -> g1092.u
  - g1092.y -> g1093.u
  - g1093.y -> g1094.u
  - g1094.y -> g1095.u
  - g1095.y -> g1096.u
  - g1096.y -> g1097.u
  - g1097.y -> g1098.u
  - g1098.y -> g1099.u
  - g1099.y -> g1100.u
  - g1100.y -> g1101.u
  - g1101.y -> g1102.u
  - g1102.y -> g1103.u
  - g1103.y -> g1104.u
  - g1104.y -> g1105.u
  - g1105.y -> g1106.u
  - g1106.y -> g1107.u
  - g1107.y -> g1108.u
  - g1108.y -> g1109.u
  - g1109.y -> g1110.u
  - g1110.y -> g1111.u
  - g1111.y -> g1112.u
  - g1112.y -> g1113.u
  - g1113.y -> g1114.u
  - g1114.y -> g1115.u
  - g1115.y -> g1116.u
  - g1116.y -> g1117.u
  - g1117.y -> g1118.u
  - g1118.y -> g1119.u
  - g1119.y -> g1120.u
  - g1120.y -> g1121.u
  - g1121.y -> g1122.u
  - g1122.y -> g1123.u
  - g1123.y -> g1124.u
  - g1124.y -> g1125.u
  - g1125.y -> g1126.u
  - g1126.y -> g1127.u
  - g1127.y -> g1128.u
  - g1128.y -> g1129.u
  - g1129.y -> g1130.u
  - g1130.y -> g1131.u
  - g1131.y -> g1132.u
  - g1132.y -> g1133.u
  - g1133.y -> g1134.u
  - g1134.y -> g1135.u
  - g1135.y -> g1136.u
  - g1136.y -> g1137.u
  - g1137.y -> g1138.u
  - g1138.y -> g1139.u
  - g1139.y -> g1140.u
  - g1140.y -> g1141.u
  - g1141.y -> g1142.u
  - g1142.y -> g1143.u
  - g1143.y -> g1144.u
  - g1144.y -> g1145.u
  - g1145.y -> g1146.u
  - g1146.y -> g1147.u
  - g1147.y -> g1148.u
  - g1148.y -> g1149.u
  - g1149.y -> g1150.u
  - g1150.y -> g1151.u
  - g1151.y -> g1152.u
  - g1152.y -> g1153.u
  - g1153.y -> g1154.u
  - g1154.y -> g1155.u
  - g1155.y -> g1156.u
  - g1156.y -> g1157.u
  - g1157.y -> g1158.u
  - g1158.y -> g1159.u
  - g1159.y -> g1160.u
  - g1160.y -> g1161.u
  - g1161.y -> g1162.u
  - g1162.y -> g1163.u
  - g1163.y -> g1164.u
  - g1164.y -> g1165.u
  - g1165.y -> g1166.u
  - g1166.y -> g1167.u
  - g1167.y -> g1168.u
  - g1168.y -> g1169.u
  - g1169.y -> g1170.u
  - g1170.y -> g1171.u
  - g1171.y -> g1172.u
  - g1172.y -> g1173.u
  - g1173.y -> g1174.u
  - g1174.y -> g1175.u
  - g1175.y -> g1176.u
  - g1176.y -> g1177.u
  - g1177.y -> g1178.u
  - g1178.y -> g1179.u
  - g1179.y -> g1180.u
  - g1180.y -> g1181.u
  - g1181.y -> g1182.u
  - g1182.y -> g1183.u
  - g1183.y -> g1184.u
  - g1184.y -> g1185.u
  - g1185.y -> g1186.u
  - g1186.y -> g1187.u
  - g1187.y -> g1188.u
  - g1188.y -> g1189.u
  - g1189.y -> g1190.u
  - g1190.y -> g1191.u
  - g1191.y -> g1192.u
  - g1192.y -> g1193.u
  - g1193.y -> g1194.u
  - g1194.y -> g1195.u
  - g1195.y -> g1196.u
  - g1196.y -> g1197.u
  - g1197.y -> g1198.u
  - g1198.y -> g1199.u
  - g1199.y -> g1200.u
  - g1200.y -> g1201.u
  - g1201.y -> g1202.u
  - g1202.y -> g1203.u
  - g1203.y -> g1204.u
  - g1204.y -> g1205.u
  - g1205.y -> g1206.u
  - g1206.y -> g1207.u
  - g1207.y -> g1208.u
  - g1208.y -> g1209.u
  - g1209.y -> g1210.u
  - g1210.y -> g1211.u
  - g1211.y -> g1212.u
  - g1212.y -> g1213.u
  - g1213.y -> g1214.u
  - g1214.y -> g1215.u
  - g1215.y -> g1216.u
  - g1216.y -> g1217.u
  - g1217.y -> g1218.u
  - g1218.y -> g1219.u
  - g1219.y -> g1220.u
  - g1220.y -> g1221.u
  - g1221.y -> g1222.u
  - g1222.y -> g1223.u
  - g1223.y -> g1224.u
  - g1224.y -> g1225.u
  - g1225.y -> g1226.u
  - g1226.y -> g1227.u
  - g1227.y -> g1228.u
  - g1228.y -> g1229.u
  - g1229.y -> g1230.u
  - g1230.y -> g1231.u
  - g1231.y -> g1232.u
  - g1232.y -> g1233.u
  - g1233.y -> g1234.u
  - g1234.y -> g1235.u
  - g1235.y -> g1236.u
  - g1236.y -> g1237.u
  - g1237.y -> g1238.u
  - g1238.y -> g1239.u
  - g1239.y -> g1240.u
  - g1240.y -> g1241.u
  - g1241.y -> g1242.u
  - g1242.y -> g1243.u
  - g1243.y -> g1244.u
  - g1244.y -> g1245.u
  - g1245.y -> g1246.u
  - g1246.y -> g1247.u
  - g1247.y -> g1248.u
  - g1248.y -> g1249.u
  - g1249.y -> g1250.u
  - g1250.y -> g1251.u
  - g1251.y -> g1252.u
  - g1252.y -> g1253.u
  - g1253.y -> g1254.u
  - g1254.y -> g1255.u
  - g1255.y -> g1256.u
  - g1256.y -> g1257.u
  - g1257.y -> g1258.u
  - g1258.y -> g1259.u
  - g1259.y -> g1260.u
  - g1260.y -> g1261.u
  - g1261.y -> g1262.u
  - g1262.y -> g1263.u
  - g1263.y -> g1264.u
  - g1264.y -> g1265.u
  - g1265.y -> g1266.u
  - g1266.y -> g1267.u
  - g1267.y -> g1268.u
  - g1268.y -> g1269.u
  - g1269.y -> g1270.u
  - g1270.y -> g1271.u
  - g1271.y -> g1272.u
  - g1272.y -> g1273.u
  - g1273.y -> g1274.u
  - g1274.y -> g1275.u
  - g1275.y -> g1276.u
  - g1276.y -> g1277.u
  - g1277.y -> g1278.u
  - g1278.y -> g1279.u
  - g1279.y -> g1280.u
  - g1280.y -> g1281.u
  - g1281.y -> g1282.u
  - g1282.y -> g1283.u
  - g1283.y -> g1284.u
  - g1284.y -> g1285.u
  - g1285.y -> g1286.u
  - g1286.y -> g1287.u
  - g1287.y -> g1288.u
  - g1288.y -> g1289.u
  - g1289.y -> g1290.u
  - g1290.y -> g1291.u
  - g1291.y -> g1292.u
  - g1292.y -> g1293.u
  - g1293.y -> g1294.u
  - g1294.y -> g1295.u
  - g1295.y -> g1296.u
  - g1296.y -> g1297.u
  - g1297.y -> g1298.u
  - g1298.y -> g1299.u
  - g1299.y -> g1300.u
  - g1300.y -> g1301.u
  - g1301.y -> g1302.u
  - g1302.y -> g1303.u
  - g1303.y -> g1304.u
  - g1304.y -> g1305.u
  - g1305.y -> g1306.u
  - g1306.y -> g1307.u
  - g1307.y -> g1308.u
  - g1308.y -> g1309.u
  - g1309.y -> g1310.u
  - g1310.y -> g1311.u
  - g1311.y -> g1312.u
  - g1312.y -> g1313.u
  - g1313.y -> g1314.u
  - g1314.y -> g1315.u
  - g1315.y -> g1316.u
  - g1316.y -> g1317.u
  - g1317.y -> g1318.u
  - g1318.y -> g1319.u
  - g1319.y -> g1320.u
  - g1320.y -> g1321.u
  - g1321.y -> g1322.u
  - g1322.y -> g1323.u
  - g1323.y -> g1324.u
  - g1324.y -> g1325.u
  - g1325.y -> g1326.u
  - g1326.y -> g1327.u
  - g1327.y -> g1328.u
  - g1328.y -> g1329.u
  - g1329.y -> g1330.u
  - g1330.y -> g1331.u
  - g1331.y -> g1332.u
  - g1332.y -> g1333.u
  - g1333.y -> g1334.u
  - g1334.y -> g1335.u
  - g1335.y -> g1336.u
  - g1336.y -> g1337.u
  - g1337.y -> g1338.u
  - g1338.y -> g1339.u
  - g1339.y -> g1340.u
  - g1340.y -> g1341.u
  - g1341.y -> g1342.u
  - g1342.y -> g1343.u
  - g1343.y -> g1344.u
  - g1344.y -> g1345.u
  - g1345.y -> g1346.u
  - g1346.y -> g1347.u
  - g1347.y -> g1348.u
  - g1348.y -> g1349.u
  - g1349.y -> g1350.u
  - g1350.y -> g1351.u
  - g1351.y -> g1352.u
  - g1352.y -> g1353.u
  - g1353.y -> g1354.u
  - g1354.y -> g1355.u
  - g1355.y -> g1356.u
  - g1356.y -> g1357.u
  - g1357.y -> g1358.u
  - g1358.y -> g1359.u
  - g1359.y -> g1360.u
  - g1360.y -> g1361.u
  - g1361.y -> g1362.u
  - g1362.y -> g1363.u
  - g1363.y -> g1364.u
  - g1364.y -> g1365.u
  - g1365.y -> g1366.u
  - g1366.y -> g1367.u
  - g1367.y -> g1368.u
  - g1368.y -> g1369.u
  - g1369.y -> g1370.u
  - g1370.y -> g1371.u
  - g1371.y -> g1372.u
  - g1372.y -> g1373.u
  - g1373.y -> g1374.u
  - g1374.y -> g1375.u
  - g1375.y -> g1376.u
  - g1376.y -> g1377.u
  - g1377.y -> g1378.u
  - g1378.y -> g1379.u
  - g1379.y -> g1380.u
  - g1380.y -> g1381.u
  - g1381.y -> g1382.u
  - g1382.y -> g1383.u
  - g1383.y -> g1384.u
  - g1384.y -> g1385.u
  - g1385.y -> g1386.u
  - g1386.y -> g1387.u
  - g1387.y -> g1388.u
  - g1388.y -> g1389.u
  - g1389.y -> g1390.u
  - g1390.y -> g1391.u
  - g1391.y -> g1392.u
  - g1392.y -> g1393.u
  - g1393.y -> g1394.u
  - g1394.y -> g1395.u
  - g1395.y -> g1396.u
  - g1396.y -> g1397.u
  - g1397.y -> g1398.u
  - g1398.y -> g1399.u
  - g1399.y -> g1400.u
  - g1400.y -> g1401.u
  - g1401.y -> g1402.u
  - g1402.y -> g1403.u
  - g1403.y -> g1404.u
  - g1404.y -> g1405.u
  - g1405.y -> g1406.u
  - g1406.y -> g1407.u
  - g1407.y -> g1408.u
  - g1408.y -> g1409.u
  - g1409.y -> g1410.u
  - g1410.y -> g1411.u
  - g1411.y -> g1412.u
  - g1412.y -> g1413.u
  - g1413.y -> g1414.u
  - g1414.y -> g1415.u
  - g1415.y -> g1416.u
  - g1416.y -> g1417.u
  - g1417.y -> g1418.u
  - g1418.y -> g1419.u
  - g1419.y -> g1420.u
  - g1420.y -> g1421.u
  - g1421.y -> g1422.u
  - g1422.y -> g1423.u
  - g1423.y -> g1424.u
  - g1424.y -> g1425.u
  - g1425.y -> g1426.u
  - g1426.y -> g1427.u
  - g1427.y -> g1428.u
  - g1428.y -> g1429.u
  - g1429.y -> g1430.u
  - g1430.y -> g1431.u
  - g1431.y -> g1432.u
  - g1432.y -> g1433.u
  - g1433.y -> g1434.u
  - g1434.y -> g1435.u
  - g1435.y -> g1436.u
  - g1436.y -> g1437.u
  - g1437.y -> g1438.u
  - g1438.y -> g1439.u
  - g1439.y -> g1440.u
  - g1440.y -> g1441.u
  - g1441.y -> g1442.u
  - g1442.y -> g1443.u
  - g1443.y -> g1444.u
  - g1444.y -> g1445.u
  - g1445.y -> g1446.u
  - g1446.y -> g1447.u
  - g1447.y -> g1448.u
  - g1448.y -> g1449.u
  - g1449.y -> g1450.u
  - g1450.y -> g1451.u
  - g1451.y -> g1452.u
  - g1452.y -> g1453.u
  - g1453.y -> g1454.u
  - g1454.y -> g1455.u
  - g1455.y -> g1456.u
  - g1456.y -> g1457.u
  - g1457.y -> g1458.u
  - g1458.y -> g1459.u
  - g1459.y -> g1460.u
  - g1460.y -> g1461.u
  - g1461.y -> g1462.u
  - g1462.y -> g1463.u
  - g1463.y -> g1464.u
  - g1464.y -> g1465.u
  - g1465.y -> g1466.u
  - g1466.y -> g1467.u
  - g1467.y -> g1468.u
  - g1468.y -> g1469.u
  - g1469.y -> g1470.u
  - g1470.y -> g1471.u
  - g1471.y -> g1472.u
  - g1472.y -> g1473.u
  - g1473.y -> g1474.u
  - g1474.y -> g1475.u
  - g1475.y -> g1476.u
  - g1476.y -> g1477.u
  - g1477.y -> g1478.u
  - g1478.y -> g1479.u
  - g1479.y -> g1480.u
  - g1480.y -> g1481.u
  - g1481.y -> g1482.u
  - g1482.y -> g1483.u
  - g1483.y -> g1484.u
  - g1484.y -> g1485.u
  - g1485.y -> g1486.u
  - g1486.y -> g1487.u
  - g1487.y -> g1488.u
  - g1488.y -> g1489.u
  - g1489.y -> g1490.u
  - g1490.y -> g1491.u
  - g1491.y -> g1492.u
  - g1492.y -> g1493.u
  - g1493.y -> g1494.u
  - g1494.y -> g1495.u
  - g1495.y -> g1496.u
  - g1496.y -> g1497.u
  - g1497.y -> g1498.u
  - g1498.y -> g1499.u
  - g1499.y -> g1500.u
  - g1500.y -> g1501.u
  - g1501.y -> g1502.u
  - g1502.y -> g1503.u
  - g1503.y -> g1504.u
  - g1504.y -> g1505.u
  - g1505.y -> g1506.u
  - g1506.y -> g1507.u
  - g1507.y -> g1508.u
  - g1508.y -> g1509.u
  - g1509.y -> g1510.u
  - g1510.y -> g1511.u
  - g1511.y -> g1512.u
  - g1512.y -> g1513.u
  - g1513.y -> g1514.u
  - g1514.y -> g1515.u
  - g1515.y -> g1516.u
  - g1516.y -> g1517.u
  - g1517.y -> g1518.u
  - g1518.y -> g1519.u
  - g1519.y -> g1520.u
  - g1520.y -> g1521.u
  - g1521.y -> g1522.u
  - g1522.y -> g1523.u
  - g1523.y -> g1524.u
  - g1524.y -> g1525.u
  - g1525.y -> g1526.u
  - g1526.y -> g1527.u
  - g1527.y -> g1528.u
  - g1528.y -> g1529.u
  - g1529.y -> g1530.u
  - g1530.y -> g1531.u
  - g1531.y -> g1532.u
  - g1532.y -> g1533.u
  - g1533.y -> g1534.u
  - g1534.y -> g1535.u
  - g1535.y -> g1536.u
  - g1536.y -> g1537.u
  - g1537.y -> g1538.u
  - g1538.y -> g1539.u
  - g1539.y -> g1540.u
  - g1540.y -> g1541.u
  - g1541.y -> g1542.u
  - g1542.y -> g1543.u
  - g1543.y -> g1544.u
  - g1544.y -> g1545.u
  - g1545.y -> g1546.u
  - g1546.y -> g1547.u
  - g1547.y -> g1548.u
  - g1548.y -> g1549.u
  - g1549.y -> g1550.u
  - g1550.y -> g1551.u
  - g1551.y -> g1552.u
  - g1552.y -> g1553.u
  - g1553.y -> g1554.u
  - g1554.y -> g1555.u
  - g1555.y -> g1556.u
  - g1556.y -> g1557.u
  - g1557.y -> g1558.u
  - g1558.y -> g1559.u
  - g1559.y -> g1560.u
  - g1560.y -> g1561.u
  - g1561.y -> g1562.u
  - g1562.y -> g1563.u
  - g1563.y -> g1564.u
  - g1564.y -> g1565.u
  - g1565.y -> g1566.u
  - g1566.y -> g1567.u
  - g1567.y -> g1568.u
  - g1568.y -> g1569.u
  - g1569.y -> g1570.u
  - g1570.y -> g1571.u
  - g1571.y -> g1572.u
  - g1572.y -> g1573.u
  - g1573.y -> g1574.u
  - g1574.y -> g1575.u
  - g1575.y -> g1576.u
  - g1576.y -> g1577.u
  - g1577.y -> g1578.u
  - g1578.y -> g1579.u
  - g1579.y -> g1580.u
  - g1580.y -> g1581.u
  - g1581.y -> g1582.u
  - g1582.y -> g1583.u
  - g1583.y -> g1584.u
  - g1584.y -> g1585.u
  - g1585.y -> g1586.u
  - g1586.y -> g1587.u
  - g1587.y -> g1588.u
  - g1588.y -> g1589.u
  - g1589.y -> g1590.u
  - g1590.y -> g1591.u
  - g1591.y -> g1592.u
  - g1592.y -> g1593.u
  - g1593.y -> g1594.u
  - g1594.y -> g1595.u
  - g1595.y -> g1596.u
  - g1596.y -> g1597.u
  - g1597.y -> g1598.u
  - g1598.y -> g1599.u
  - g1599.y -> g1600.u
  - g1600.y -> g1601.u
  - g1601.y -> g1602.u
  - g1602.y -> g1603.u
  - g1603.y -> g1604.u
  - g1604.y -> g1605.u
  - g1605.y -> g1606.u
  - g1606.y -> g1607.u
  - g1607.y -> g1608.u
  - g1608.y -> g1609.u
  - g1609.y -> g1610.u
  - g1610.y -> g1611.u
  - g1611.y -> g1612.u
  - g1612.y -> g1613.u
  - g1613.y -> g1614.u
  - g1614.y -> g1615.u
  - g1615.y -> g1616.u
  - g1616.y -> g1617.u
  - g1617.y -> g1618.u
  - g1618.y -> g1619.u
  - g1619.y -> g1620.u
  - g1620.y -> g1621.u
  - g1621.y -> g1622.u
  - g1622.y -> g1623.u
  - g1623.y -> g1624.u
  - g1624.y -> g1625.u
  - g1625.y -> g1626.u
  - g1626.y -> g1627.u
  - g1627.y -> g1628.u
  - g1628.y -> g1629.u
  - g1629.y -> g1630.u
  - g1630.y -> g1631.u
  - g1631.y -> g1632.u
  - g1632.y -> g1633.u
  - g1633.y -> g1634.u
  - g1634.y -> g1635.u
  - g1635.y -> g1636.u
  - g1636.y -> g1637.u
  - g1637.y -> g1638.u
  - g1638.y -> g1639.u
  - g1639.y -> g1640.u
  - g1640.y -> g1641.u
  - g1641.y -> g1642.u
  - g1642.y -> g1643.u
  - g1643.y -> g1644.u
  - g1644.y -> g1645.u
  - g1645.y -> g1646.u
  - g1646.y -> g1647.u
  - g1647.y -> g1648.u
  - g1648.y -> g1649.u
  - g1649.y -> g1650.u
  - g1650.y -> g1651.u
  - g1651.y -> g1652.u
  - g1652.y -> g1653.u
  - g1653.y -> g1654.u
  - g1654.y -> g1655.u
  - g1655.y -> g1656.u
  - g1656.y -> g1657.u
  - g1657.y -> g1658.u
  - g1658.y -> g1659.u
  - g1659.y -> g1660.u
  - g1660.y -> g1661.u
  - g1661.y -> g1662.u
  - g1662.y -> g1663.u
  - g1663.y -> g1664.u
  - g1664.y -> g1665.u
  - g1665.y -> g1666.u
  - g1666.y -> g1667.u
  - g1667.y -> g1668.u
  - g1668.y -> g1669.u
  - g1669.y -> g1670.u
  - g1670.y -> g1671.u
  - g1671.y -> g1672.u
  - g1672.y -> g1673.u
  - g1673.y -> g1674.u
  - g1674.y -> g1675.u
  - g1675.y -> g1676.u
  - g1676.y -> g1677.u
  - g1677.y -> g1678.u
  - g1678.y -> g1679.u
  - g1679.y -> g1680.u
  - g1680.y -> g1681.u
  - g1681.y -> g1682.u
  - g1682.y -> g1683.u
  - g1683.y -> g1684.u
  - g1684.y -> g1685.u
  - g1685.y -> g1686.u
  - g1686.y -> g1687.u
  - g1687.y -> g1688.u
  - g1688.y -> g1689.u
  - g1689.y -> g1690.u
  - g1690.y -> g1691.u
  - g1691.y -> g1692.u
  - g1692.y -> g1693.u
  - g1693.y -> g1694.u
  - g1694.y -> g1695.u
  - g1695.y -> g1696.u
  - g1696.y -> g1697.u
  - g1697.y -> g1698.u
  - g1698.y -> g1699.u
  - g1699.y -> g1700.u
  - g1700.y -> g1701.u
  - g1701.y -> g1702.u
  - g1702.y -> g1703.u
  - g1703.y -> g1704.u
  - g1704.y -> g1705.u
  - g1705.y -> g1706.u
  - g1706.y -> g1707.u
  - g1707.y -> g1708.u
  - g1708.y -> g1709.u
  - g1709.y -> g1710.u
  - g1710.y -> g1711.u
  - g1711.y -> g1712.u
  - g1712.y -> g1713.u
  - g1713.y -> g1714.u
  - g1714.y -> g1715.u
  - g1715.y -> g1716.u
  - g1716.y -> g1717.u
  - g1717.y -> g1718.u
  - g1718.y -> g1719.u
  - g1719.y -> g1720.u
  - g1720.y -> g1721.u
  - g1721.y -> g1722.u
  - g1722.y -> g1723.u
  - g1723.y -> g1724.u
  - g1724.y -> g1725.u
  - g1725.y -> g1726.u
  - g1726.y -> g1727.u
  - g1727.y -> g1728.u
  - g1728.y -> g1729.u
  - g1729.y -> g1730.u
  - g1730.y -> g1731.u
  - g1731.y -> g1732.u
  - g1732.y -> g1733.u
  - g1733.y -> g1734.u
  - g1734.y -> g1735.u
  - g1735.y -> g1736.u
  - g1736.y -> g1737.u
  - g1737.y -> g1738.u
  - g1738.y -> g1739.u
  - g1739.y -> g1740.u
  - g1740.y -> g1741.u
  - g1741.y -> g1742.u
  - g1742.y -> g1743.u
  - g1743.y -> g1744.u
  - g1744.y -> g1745.u
  - g1745.y -> g1746.u
  - g1746.y -> g1747.u
  - g1747.y -> g1748.u
  - g1748.y -> g1749.u
  - g1749.y -> g1750.u
  - g1750.y -> g1751.u
  - g1751.y -> g1752.u
  - g1752.y -> g1753.u
  - g1753.y -> g1754.u
  - g1754.y -> g1755.u
  - g1755.y -> g1756.u
  - g1756.y -> g1757.u
  - g1757.y -> g1758.u
  - g1758.y -> g1759.u
  - g1759.y -> g1760.u
  - g1760.y -> g1761.u
  - g1761.y -> g1762.u
  - g1762.y -> g1763.u
  - g1763.y -> g1764.u
  - g1764.y -> g1765.u
  - g1765.y -> g1766.u
  - g1766.y -> g1767.u
  - g1767.y -> g1768.u
  - g1768.y -> g1769.u
  - g1769.y -> g1770.u
  - g1770.y -> g1771.u
  - g1771.y -> g1772.u
  - g1772.y -> g1773.u
  - g1773.y -> g1774.u
  - g1774.y -> g1775.u
  - g1775.y -> g1776.u
  - g1776.y -> g1777.u
  - g1777.y -> g1778.u
  - g1778.y -> g1779.u
  - g1779.y -> g1780.u
  - g1780.y -> g1781.u
  - g1781.y -> g1782.u
  - g1782.y -> g1783.u
  - g1783.y -> g1784.u
  - g1784.y -> g1785.u
  - g1785.y -> g1786.u
  - g1786.y -> g1787.u
  - g1787.y -> g1788.u
  - g1788.y -> g1789.u
  - g1789.y -> g1790.u
  - g1790.y -> g1791.u
  - g1791.y -> g1792.u
  - g1792.y -> g1793.u
  - g1793.y -> g1794.u
  - g1794.y -> g1795.u
  - g1795.y -> g1796.u
  - g1796.y -> g1797.u
  - g1797.y -> g1798.u
  - g1798.y -> g1799.u
  - g1799.y -> g1800.u
  - g1800.y -> g1801.u
  - g1801.y -> g1802.u
  - g1802.y -> g1803.u
  - g1803.y -> g1804.u
  - g1804.y -> g1805.u
  - g1805.y -> g1806.u
  - g1806.y -> g1807.u
  - g1807.y -> g1808.u
  - g1808.y -> g1809.u
  - g1809.y -> g1810.u
  - g1810.y -> g1811.u
  - g1811.y -> g1812.u
  - g1812.y -> g1813.u
  - g1813.y -> g1814.u
  - g1814.y -> g1815.u
  - g1815.y -> g1816.u
  - g1816.y -> g1817.u
  - g1817.y -> g1818.u
  - g1818.y -> g1819.u
  - g1819.y -> g1820.u
  - g1820.y -> g1821.u
  - g1821.y -> g1822.u
  - g1822.y -> g1823.u
  - g1823.y -> g1824.u
  - g1824.y -> g1825.u
  - g1825.y -> g1826.u
  - g1826.y -> g1827.u
  - g1827.y -> g1828.u
  - g1828.y -> g1829.u
  - g1829.y -> g1830.u
  - g1830.y -> g1831.u
  - g1831.y -> g1832.u
  - g1832.y -> g1833.u
  - g1833.y -> g1834.u
  - g1834.y -> g1835.u
  - g1835.y -> g1836.u
  - g1836.y -> g1837.u
  - g1837.y -> g1838.u
  - g1838.y -> g1839.u
  - g1839.y -> g1840.u
  - g1840.y -> g1841.u
  - g1841.y -> g1842.u
  - g1842.y -> g1843.u
  - g1843.y -> g1844.u
  - g1844.y -> g1845.u
  - g1845.y -> g1846.u
  - g1846.y -> g1847.u
  - g1847.y -> g1848.u
  - g1848.y -> g1849.u
  - g1849.y -> g1850.u
  - g1850.y -> g1851.u
  - g1851.y -> g1852.u
  - g1852.y -> g1853.u
  - g1853.y -> g1854.u
  - g1854.y -> g1855.u
  - g1855.y -> g1856.u
  - g1856.y -> g1857.u
  - g1857.y -> g1858.u
  - g1858.y -> g1859.u
  - g1859.y -> g1860.u
  - g1860.y -> g1861.u
  - g1861.y -> g1862.u
  - g1862.y -> g1863.u
  - g1863.y -> g1864.u
  - g1864.y -> g1865.u
  - g1865.y -> g1866.u
  - g1866.y -> g1867.u
  - g1867.y -> g1868.u
  - g1868.y -> g1869.u
  - g1869.y -> g1870.u
  - g1870.y -> g1871.u
  - g1871.y -> g1872.u
  - g1872.y -> g1873.u
  - g1873.y -> g1874.u
  - g1874.y -> g1875.u
  - g1875.y -> g1876.u
  - g1876.y -> g1877.u
  - g1877.y -> g1878.u
  - g1878.y -> g1879.u
  - g1879.y -> g1880.u
  - g1880.y -> g1881.u
  - g1881.y -> g1882.u
  - g1882.y -> g1883.u
  - g1883.y -> g1884.u
  - g1884.y -> g1885.u
  - g1885.y -> g1886.u
  - g1886.y -> g1887.u
  - g1887.y -> g1888.u
  - g1888.y -> g1889.u
  - g1889.y -> g1890.u
  - g1890.y -> g1891.u
  - g1891.y -> g1892.u
  - g1892.y -> g1893.u
  - g1893.y -> g1894.u
  - g1894.y -> g1895.u
  - g1895.y -> g1896.u
  - g1896.y -> g1897.u
  - g1897.y -> g1898.u
  - g1898.y -> g1899.u
  - g1899.y -> g1900.u
  - g1900.y -> g1901.u
  - g1901.y -> g1902.u
  - g1902.y -> g1903.u
  - g1903.y -> g1904.u
  - g1904.y -> g1905.u
  - g1905.y -> g1906.u
  - g1906.y -> g1907.u
  - g1907.y -> g1908.u
  - g1908.y -> g1909.u
  - g1909.y -> g1910.u
  - g1910.y -> g1911.u
  - g1911.y -> g1912.u
  - g1912.y -> g1913.u
  - g1913.y -> g1914.u
  - g1914.y -> g1915.u
  - g1915.y -> g1916.u
  - g1916.y -> g1917.u
  - g1917.y -> g1918.u
  - g1918.y -> g1919.u
  - g1919.y -> g1920.u
  - g1920.y -> g1921.u
  - g1921.y -> g1922.u
  - g1922.y -> g1923.u
  - g1923.y -> g1924.u
  - g1924.y -> g1925.u
  - g1925.y -> g1926.u
  - g1926.y -> g1927.u
  - g1927.y -> g1928.u
  - g1928.y -> g1929.u
  - g1929.y -> g1930.u
  - g1930.y -> g1931.u
  - g1931.y -> g1932.u
  - g1932.y -> g1933.u
  - g1933.y -> g1934.u
  - g1934.y -> g1935.u
  - g1935.y -> g1936.u
  - g1936.y -> g1937.u
  - g1937.y -> g1938.u
  - g1938.y -> g1939.u
  - g1939.y -> g1940.u
  - g1940.y -> g1941.u
  - g1941.y -> g1942.u
  - g1942.y -> g1943.u
  - g1943.y -> g1944.u
  - g1944.y -> g1945.u
  - g1945.y -> g1946.u
  - g1946.y -> g1947.u
  - g1947.y -> g1948.u
  - g1948.y -> g1949.u
  - g1949.y -> g1950.u
  - g1950.y -> g1951.u
  - g1951.y -> g1952.u
  - g1952.y -> g1953.u
  - g1953.y -> g1954.u
  - g1954.y -> g1955.u
  - g1955.y -> g1956.u
  - g1956.y -> g1957.u
  - g1957.y -> g1958.u
  - g1958.y -> g1959.u
  - g1959.y -> g1960.u
  - g1960.y -> g1961.u
  - g1961.y -> g1962.u
  - g1962.y -> g1963.u
  - g1963.y -> g1964.u
  - g1964.y -> g1965.u
  - g1965.y -> g1966.u
  - g1966.y -> g1967.u
  - g1967.y -> g1968.u
  - g1968.y -> g1969.u
  - g1969.y -> g1970.u
  - g1970.y -> g1971.u
  - g1971.y -> g1972.u
  - g1972.y -> g1973.u
  - g1973.y -> g1974.u
  - g1974.y -> g1975.u
  - g1975.y -> g1976.u
  - g1976.y -> g1977.u
  - g1977.y -> g1978.u
  - g1978.y -> g1979.u
  - g1979.y -> g1980.u
  - g1980.y -> g1981.u
  - g1981.y -> g1982.u
  - g1982.y -> g1983.u
  - g1983.y -> g1984.u
  - g1984.y -> g1985.u
  - g1985.y -> g1986.u
  - g1986.y -> g1987.u
  - g1987.y -> g1988.u
  - g1988.y -> g1989.u
  - g1989.y -> g1990.u
  - g1990.y -> g1991.u
  - g1991.y -> g1992.u
  - g1992.y -> g1993.u
  - g1993.y -> g1994.u
  - g1994.y -> g1995.u
  - g1995.y -> g1996.u
  - g1996.y -> g1997.u
  - g1997.y -> g1998.u
  - g1998.y -> g1999.u
  - g1999.y -> g2000.u
  - g2000.y -> g2001.u
  - g2001.y -> g2002.u
  - g2002.y -> g2003.u
  - g2003.y -> g2004.u
  - g2004.y -> g2005.u
  - g2005.y -> g2006.u
  - g2006.y -> g2007.u
  - g2007.y -> g2008.u
  - g2008.y -> g2009.u
  - g2009.y -> g2010.u
  - g2010.y -> g2011.u
  - g2011.y -> g2012.u
  - g2012.y -> g2013.u
  - g2013.y -> g2014.u
  - g2014.y -> g2015.u
  - g2015.y -> g2016.u
  - g2016.y -> g2017.u
  - g2017.y -> g2018.u
  - g2018.y -> g2019.u
  - g2019.y -> g2020.u
  - g2020.y -> g2021.u
  - g2021.y -> g2022.u
  - g2022.y -> g2023.u
  - g2023.y -> g2024.u
  - g2024.y -> g2025.u
  - g2025.y -> g2026.u
  - g2026.y -> g2027.u
  - g2027.y -> g2028.u
  - g2028.y -> g2029.u
  - g2029.y -> g2030.u
  - g2030.y -> g2031.u
  - g2031.y -> g2032.u
  - g2032.y -> g2033.u
  - g2033.y -> g2034.u
  - g2034.y -> g2035.u
  - g2035.y -> g2036.u
  - g2036.y -> g2037.u
  - g2037.y -> g2038.u
  - g2038.y -> g2039.u
  - g2039.y -> g2040.u
  - g2040.y -> g2041.u
  - g2041.y -> g2042.u
  - g2042.y -> g2043.u
  - g2043.y -> g2044.u
  - g2044.y -> g2045.u
  - g2045.y -> g2046.u
  - g2046.y -> g2047.u
  - g2047.y -> g2048.u
  - g2048.y -> g2049.u
  - g2049.y -> g2050.u
  - g2050.y -> g2051.u
  - g2051.y -> g2052.u
  - g2052.y -> g2053.u
  - g2053.y -> g2054.u
  - g2054.y -> g2055.u
  - g2055.y -> g2056.u
  - g2056.y -> g2057.u
  - g2057.y -> g2058.u
  - g2058.y -> g2059.u
  - g2059.y -> g2060.u
  - g2060.y -> g2061.u
  - g2061.y -> g2062.u
  - g2062.y -> g2063.u
  - g2063.y -> g2064.u
  - g2064.y -> g2065.u
  - g2065.y -> g2066.u
  - g2066.y -> g2067.u
  - g2067.y -> g2068.u
  - g2068.y -> g2069.u
  - g2069.y -> g2070.u
  - g2070.y -> g2071.u
  - g2071.y -> g2072.u
  - g2072.y -> g2073.u
  - g2073.y -> g2074.u
  - g2074.y -> g2075.u
  - g2075.y -> g2076.u
  - g2076.y -> g2077.u
  - g2077.y -> g2078.u
  - g2078.y -> g2079.u
  - g2079.y -> g2080.u
  - g2080.y -> g2081.u
  - g2081.y -> g2082.u
  - g2082.y -> g2083.u
  - g2083.y -> g2084.u
  - g2084.y -> g2085.u
  - g2085.y -> g2086.u
  - g2086.y -> g2087.u
  - g2087.y -> g2088.u
  - g2088.y -> g2089.u
  - g2089.y -> g2090.u
  - g2090.y -> g2091.u
  - g2091.y -> g2092.u
  - g2092.y -> g2093.u
  - g2093.y -> g2094.u
  - g2094.y -> g2095.u
  - g2095.y -> g2096.u
  - g2096.y -> g2097.u
  - g2097.y -> g2098.u
  - g2098.y -> g2099.u
  - g2099.y -> g2100.u
  - g2100.y -> g2101.u
  - g2101.y -> g2102.u
  - g2102.y -> g2103.u
  - g2103.y -> g2104.u
  - g2104.y -> g2105.u
  - g2105.y -> g2106.u
  - g2106.y -> g2107.u
  - g2107.y -> g2108.u
  - g2108.y -> g2109.u
  - g2109.y -> g2110.u
  - g2110.y -> g2111.u
  - g2111.y -> g2112.u
  - g2112.y -> g2113.u
  - g2113.y -> g2114.u
  - g2114.y -> g2115.u
  - g2115.y -> g2116.u
  - g2116.y -> g2117.u
  - g2117.y -> g2118.u
  - g2118.y -> g2119.u
  - g2119.y -> g2120.u
  - g2120.y -> g2121.u
  - g2121.y -> g2122.u
  - g2122.y -> g2123.u
  - g2123.y -> g2124.u
  - g2124.y -> g2125.u
  - g2125.y -> g2126.u
  - g2126.y -> g2127.u
  - g2127.y -> g2128.u
  - g2128.y -> g2129.u
  - g2129.y -> g2130.u
  - g2130.y -> g2131.u
  - g2131.y -> g2132.u
  - g2132.y -> g2133.u
  - g2133.y -> g2134.u
  - g2134.y -> g2135.u
  - g2135.y -> g2136.u
  - g2136.y -> g2137.u
  - g2137.y -> g2138.u
  - g2138.y -> g2139.u
  - g2139.y -> g2140.u
  - g2140.y -> g2141.u
  - g2141.y -> g2142.u
  - g2142.y -> g2143.u
  - g2143.y -> g2144.u
  - g2144.y -> g2145.u
  - g2145.y -> g2146.u
  - g2146.y -> g2147.u
  - g2147.y -> g2148.u
  - g2148.y -> g2149.u
  - g2149.y -> g2150.u
  - g2150.y -> g2151.u
  - g2151.y -> g2152.u
  - g2152.y -> g2153.u
  - g2153.y -> g2154.u
  - g2154.y -> g2155.u
  - g2155.y -> g2156.u
  - g2156.y -> g2157.u
  - g2157.y -> g2158.u
  - g2158.y -> g2159.u
  - g2159.y -> g2160.u
  - g2160.y -> g2161.u
  - g2161.y -> g2162.u
  - g2162.y -> g2163.u
  - g2163.y -> g2164.u
  - g2164.y -> g2165.u
  - g2165.y -> g2166.u
  - g2166.y -> g2167.u
  - g2167.y -> g2168.u
  - g2168.y -> g2169.u
  - g2169.y -> g2170.u
  - g2170.y -> g2171.u
  - g2171.y -> g2172.u
  - g2172.y -> g2173.u
  - g2173.y -> g2174.u
  - g2174.y -> g2175.u
  - g2175.y -> g2176.u
  - g2176.y -> g2177.u
  - g2177.y -> g2178.u
  - g2178.y -> g2179.u
  - g2179.y -> g2180.u
  - g2180.y -> g2181.u
  - g2181.y -> g2182.u
  - g2182.y -> g2183.u
  - g2183.y -> g2184.u
  - g2184.y -> g2185.u
  - g2185.y -> g2186.u
  - g2186.y -> g2187.u
  - g2187.y -> g2188.u
  - g2188.y -> g2189.u
  - g2189.y -> g2190.u
  - g2190.y -> g2191.u
  - g2191.y -> g2192.u
  - g2192.y -> g2193.u
  - g2193.y -> g2194.u
  - g2194.y -> g2195.u
  - g2195.y -> g2196.u
  - g2196.y -> g2197.u
  - g2197.y -> g2198.u
  - g2198.y -> g2199.u
  - g2199.y -> g2200.u
  - g2200.y -> g2201.u
  - g2201.y -> g2202.u
  - g2202.y -> g2203.u
  - g2203.y -> g2204.u
  - g2204.y -> g2205.u
  - g2205.y -> g2206.u
  - g2206.y -> g2207.u
  - g2207.y -> g2208.u
  - g2208.y -> g2209.u
  - g2209.y -> g2210.u
  - g2210.y -> g2211.u
  - g2211.y -> g2212.u
  - g2212.y -> g2213.u
  - g2213.y -> g2214.u
  - g2214.y -> g2215.u
  - g2215.y -> g2216.u
  - g2216.y -> g2217.u
  - g2217.y -> g2218.u
  - g2218.y -> g2219.u
  - g2219.y -> g2220.u
  - g2220.y -> g2221.u
  - g2221.y -> g2222.u
  - g2222.y -> g2223.u
  - g2223.y -> g2224.u
  - g2224.y -> g2225.u
  - g2225.y -> g2226.u
  - g2226.y -> g2227.u
  - g2227.y -> g2228.u
  - g2228.y -> g2229.u
  - g2229.y -> g2230.u
  - g2230.y -> g2231.u
  - g2231.y -> g2232.u
  - g2232.y -> g2233.u
  - g2233.y -> g2234.u
  - g2234.y -> g2235.u
  - g2235.y -> g2236.u
  - g2236.y -> g2237.u
  - g2237.y -> g2238.u
  - g2238.y -> g2239.u
  - g2239.y -> g2240.u
  - g2240.y -> g2241.u
  - g2241.y -> g2242.u
  - g2242.y -> g2243.u
  - g2243.y -> g2244.u
  - g2244.y -> g2245.u
  - g2245.y -> g2246.u
  - g2246.y -> g2247.u
  - g2247.y -> g2248.u
  - g2248.y -> g2249.u
  - g2249.y -> g2250.u
  - g2250.y -> g2251.u
  - g2251.y -> g2252.u
  - g2252.y -> g2253.u
  - g2253.y -> g2254.u
  - g2254.y -> g2255.u
  - g2255.y -> g2256.u
  - g2256.y -> g2257.u
  - g2257.y -> g2258.u
  - g2258.y -> g2259.u
  - g2259.y -> g2260.u
  - g2260.y -> g2261.u
  - g2261.y -> g2262.u
  - g2262.y -> g2263.u
  - g2263.y -> g2264.u
  - g2264.y -> g2265.u
  - g2265.y -> g2266.u
  - g2266.y -> g2267.u
  - g2267.y -> g2268.u
  - g2268.y -> g2269.u
  - g2269.y -> g2270.u
  - g2270.y -> g2271.u
  - g2271.y -> g2272.u
  - g2272.y -> g2273.u
  - g2273.y -> g2274.u
  - g2274.y -> g2275.u
  - g2275.y -> g2276.u
  - g2276.y -> g2277.u
  - g2277.y -> g2278.u
  - g2278.y -> g2279.u
  - g2279.y -> g2280.u
  - g2280.y -> g2281.u
  - g2281.y -> g2282.u
  - g2282.y -> g2283.u
  - g2283.y -> g2284.u
  - g2284.y -> g2285.u
  - g2285.y -> g2286.u
  - g2286.y -> g2287.u
  - g2287.y -> g2288.u
  - g2288.y -> g2289.u
  - g2289.y -> g2290.u
  - g2290.y -> g2291.u
  - g2291.y -> g2292.u
  - g2292.y -> g2293.u
  - g2293.y -> g2294.u
  - g2294.y -> g2295.u
  - g2295.y -> g2296.u
  - g2296.y -> g2297.u
  - g2297.y -> g2298.u
  - g2298.y -> g2299.u
  - g2299.y -> g2300.u
  - g2300.y -> g2301.u
  - g2301.y -> g2302.u
  - g2302.y -> g2303.u
  - g2303.y -> g2304.u
  - g2304.y -> g2305.u
  - g2305.y -> g2306.u
  - g2306.y -> g2307.u
  - g2307.y -> g2308.u
  - g2308.y -> g2309.u
  - g2309.y -> g2310.u
  - g2310.y -> g2311.u
  - g2311.y -> g2312.u
  - g2312.y -> g2313.u
  - g2313.y -> g2314.u
  - g2314.y -> g2315.u
  - g2315.y -> g2316.u
  - g2316.y -> g2317.u
  - g2317.y -> g2318.u
  - g2318.y -> g2319.u
  - g2319.y -> g2320.u
  - g2320.y -> g2321.u
  - g2321.y -> g2322.u
  - g2322.y -> g2323.u
  - g2323.y -> g2324.u
  - g2324.y -> g2325.u
  - g2325.y -> g2326.u
  - g2326.y -> g2327.u
  - g2327.y -> g2328.u
  - g2328.y -> g2329.u
  - g2329.y -> g2330.u
  - g2330.y -> g2331.u
  - g2331.y -> g2332.u
  - g2332.y -> g2333.u
  - g2333.y -> g2334.u
  - g2334.y -> g2335.u
  - g2335.y -> g2336.u
  - g2336.y -> g2337.u
  - g2337.y -> g2338.u
  - g2338.y -> g2339.u
  - g2339.y -> g2340.u
  - g2340.y -> g2341.u
  - g2341.y -> g2342.u
  - g2342.y -> g2343.u
  - g2343.y -> g2344.u
  - g2344.y -> g2345.u
  - g2345.y -> g2346.u
  - g2346.y -> g2347.u
  - g2347.y -> g2348.u
  - g2348.y -> g2349.u
  - g2349.y -> g2350.u
  - g2350.y -> g2351.u
  - g2351.y -> g2352.u
  - g2352.y -> g2353.u
  - g2353.y -> g2354.u
  - g2354.y -> g2355.u
  - g2355.y -> g2356.u
  - g2356.y -> g2357.u
  - g2357.y -> g2358.u
  - g2358.y -> g2359.u
  - g2359.y -> g2360.u
  - g2360.y -> g2361.u
  - g2361.y -> g2362.u
  - g2362.y -> g2363.u
  - g2363.y -> g2364.u
  - g2364.y -> g2365.u
  - g2365.y -> g2366.u
  - g2366.y -> g2367.u
  - g2367.y -> g2368.u
  - g2368.y -> g2369.u
  - g2369.y -> g2370.u
  - g2370.y -> g2371.u
  - g2371.y -> g2372.u
  - g2372.y -> g2373.u
  - g2373.y -> g2374.u
  - g2374.y -> g2375.u
  - g2375.y -> g2376.u
  - g2376.y -> g2377.u
  - g2377.y -> g2378.u
  - g2378.y -> g2379.u
  - g2379.y -> g2380.u
  - g2380.y -> g2381.u
  - g2381.y -> g2382.u
  - g2382.y -> g2383.u
  - g2383.y -> g2384.u
  - g2384.y -> g2385.u
  - g2385.y -> g2386.u
  - g2386.y -> g2387.u
  - g2387.y -> g2388.u
  - g2388.y -> g2389.u
  - g2389.y -> g2390.u
  - g2390.y -> g2391.u
  - g2391.y -> g2392.u
  - g2392.y -> g2393.u
  - g2393.y -> g2394.u
  - g2394.y -> g2395.u
  - g2395.y -> g2396.u
  - g2396.y -> g2397.u
  - g2397.y -> g2398.u
  - g2398.y -> g2399.u
  - g2399.y -> g2400.u
  - g2400.y -> g2401.u
  - g2401.y -> g2402.u
  - g2402.y -> g2403.u
  - g2403.y -> g2404.u
  - g2404.y -> g2405.u
  - g2405.y -> g2406.u
  - g2406.y -> g2407.u
  - g2407.y -> g2408.u
  - g2408.y -> g2409.u
  - g2409.y -> g2410.u
  - g2410.y -> g2411.u
  - g2411.y -> g2412.u
  - g2412.y -> g2413.u
  - g2413.y -> g2414.u
  - g2414.y -> g2415.u
  - g2415.y -> g2416.u
  - g2416.y -> g2417.u
  - g2417.y -> g2418.u
  - g2418.y -> g2419.u
  - g2419.y -> g2420.u
  - g2420.y -> g2421.u
  - g2421.y -> g2422.u
  - g2422.y -> g2423.u
  - g2423.y -> g2424.u
  - g2424.y -> g2425.u
  - g2425.y -> g2426.u
  - g2426.y -> g2427.u
  - g2427.y -> g2428.u
  - g2428.y -> g2429.u
  - g2429.y -> g2430.u
  - g2430.y -> g2431.u
  - g2431.y -> g2432.u
  - g2432.y -> g2433.u
  - g2433.y -> g2434.u
  - g2434.y -> g2435.u
  - g2435.y -> g2436.u
  - g2436.y -> g2437.u
  - g2437.y -> g2438.u
  - g2438.y -> g2439.u
  - g2439.y -> g2440.u
  - g2440.y -> g2441.u
  - g2441.y -> g2442.u
  - g2442.y -> g2443.u
  - g2443.y -> g2444.u
  - g2444.y -> g2445.u
  - g2445.y -> g2446.u
  - g2446.y -> g2447.u
  - g2447.y -> g2448.u
  - g2448.y -> g2449.u
  - g2449.y -> g2450.u
  - g2450.y -> g2451.u
  - g2451.y -> g2452.u
  - g2452.y -> g2453.u
  - g2453.y -> g2454.u
  - g2454.y -> g2455.u
  - g2455.y -> g2456.u
  - g2456.y -> g2457.u
  - g2457.y -> g2458.u
  - g2458.y -> g2459.u
  - g2459.y -> g2460.u
  - g2460.y -> g2461.u
  - g2461.y -> g2462.u
  - g2462.y -> g2463.u
  - g2463.y -> g2464.u
  - g2464.y -> g2465.u
  - g2465.y -> g2466.u
  - g2466.y -> g2467.u
  - g2467.y -> g2468.u
  - g2468.y -> g2469.u
  - g2469.y -> g2470.u
  - g2470.y -> g2471.u
  - g2471.y -> g2472.u
  - g2472.y -> g2473.u
  - g2473.y -> g2474.u
  - g2474.y -> g2475.u
  - g2475.y -> g2476.u
  - g2476.y -> g2477.u
  - g2477.y -> g2478.u
  - g2478.y -> g2479.u
  - g2479.y -> g2480.u
  - g2480.y -> g2481.u
  - g2481.y -> g2482.u
  - g2482.y -> g2483.u
  - g2483.y -> g2484.u
  - g2484.y -> g2485.u
  - g2485.y -> g2486.u
  - g2486.y -> g2487.u
  - g2487.y -> g2488.u
  - g2488.y -> g2489.u
  - g2489.y -> g2490.u
  - g2490.y -> g2491.u
  - g2491.y -> g2492.u
  - g2492.y -> g2493.u
  - g2493.y -> g2494.u
  - g2494.y -> g2495.u
  - g2495.y -> g2496.u
  - g2496.y -> g2497.u
  - g2497.y -> g2498.u
  - g2498.y -> g2499.u
  - g2499.y -> g2500.u
  - g2500.y -> g2501.u
  - g2501.y -> g2502.u
  - g2502.y -> g2503.u
  - g2503.y -> g2504.u
  - g2504.y -> g2505.u
  - g2505.y -> g2506.u
  - g2506.y -> g2507.u
  - g2507.y -> g2508.u
  - g2508.y -> g2509.u
  - g2509.y -> g2510.u
  - g2510.y -> g2511.u
  - g2511.y -> g2512.u
  - g2512.y -> g2513.u
  - g2513.y -> g2514.u
  - g2514.y -> g2515.u
  - g2515.y -> g2516.u
  - g2516.y -> g2517.u
  - g2517.y -> g2518.u
  - g2518.y -> g2519.u
  - g2519.y -> g2520.u
  - g2520.y -> g2521.u
  - g2521.y -> g2522.u
  - g2522.y -> g2523.u
  - g2523.y -> g2524.u
  - g2524.y -> g2525.u
  - g2525.y -> g2526.u
  - g2526.y -> g2527.u
  - g2527.y -> g2528.u
  - g2528.y -> g2529.u
  - g2529.y -> g2530.u
  - g2530.y -> g2531.u
  - g2531.y -> g2532.u
  - g2532.y -> g2533.u
  - g2533.y -> g2534.u
  - g2534.y -> g2535.u
  - g2535.y -> g2536.u
  - g2536.y -> g2537.u
  - g2537.y -> g2538.u
  - g2538.y -> g2539.u
  - g2539.y -> g2540.u
  - g2540.y -> g2541.u
  - g2541.y -> g2542.u
  - g2542.y -> g2543.u
  - g2543.y -> g2544.u
  - g2544.y -> g2545.u
  - g2545.y -> g2546.u
  - g2546.y -> g2547.u
  - g2547.y -> g2548.u
  - g2548.y -> g2549.u
  - g2549.y -> g2550.u
  - g2550.y -> g2551.u
  - g2551.y -> g2552.u
  - g2552.y -> g2553.u
  - g2553.y -> g2554.u
  - g2554.y -> g2555.u
  - g2555.y -> g2556.u
  - g2556.y -> g2557.u
  - g2557.y -> g2558.u
  - g2558.y -> g2559.u
  - g2559.y -> g2560.u
  - g2560.y -> g2561.u
  - g2561.y -> g2562.u
  - g2562.y -> g2563.u
  - g2563.y -> g2564.u
  - g2564.y -> g2565.u
  - g2565.y -> g2566.u
  - g2566.y -> g2567.u
  - g2567.y -> g2568.u
  - g2568.y -> g2569.u
  - g2569.y -> g2570.u
  - g2570.y -> g2571.u
  - g2571.y -> g2572.u
  - g2572.y -> g2573.u
  - g2573.y -> g2574.u
  - g2574.y -> g2575.u
  - g2575.y -> g2576.u
  - g2576.y -> g2577.u
  - g2577.y -> g2578.u
  - g2578.y -> g2579.u
  - g2579.y -> g2580.u
  - g2580.y -> g2581.u
  - g2581.y -> g2582.u
  - g2582.y -> g2583.u
  - g2583.y -> g2584.u
  - g2584.y -> g2585.u
  - g2585.y -> g2586.u
  - g2586.y -> g2587.u
  - g2587.y -> g2588.u
  - g2588.y -> g2589.u
  - g2589.y -> g2590.u
  - g2590.y -> g2591.u
  - g2591.y -> g2592.u
  - g2592.y -> g2593.u
  - g2593.y -> g2594.u
  - g2594.y -> g2595.u
  - g2595.y -> g2596.u
  - g2596.y -> g2597.u
  - g2597.y -> g2598.u
  - g2598.y -> g2599.u
  - g2599.y -> g2600.u
  - g2600.y -> g2601.u
  - g2601.y -> g2602.u
  - g2602.y -> g2603.u
  - g2603.y -> g2604.u
  - g2604.y -> g2605.u
  - g2605.y -> g2606.u
  - g2606.y -> g2607.u
  - g2607.y -> g2608.u
  - g2608.y -> g2609.u
  - g2609.y -> g2610.u
  - g2610.y -> g2611.u
  - g2611.y -> g2612.u
  - g2612.y -> g2613.u
  - g2613.y -> g2614.u
  - g2614.y -> g2615.u
  - g2615.y -> g2616.u
  - g2616.y -> g2617.u
  - g2617.y -> g2618.u
  - g2618.y -> g2619.u
  - g2619.y -> g2620.u
  - g2620.y -> g2621.u
  - g2621.y -> g2622.u
  - g2622.y -> g2623.u
  - g2623.y -> g2624.u
  - g2624.y -> g2625.u
  - g2625.y -> g2626.u
  - g2626.y -> g2627.u
  - g2627.y -> g2628.u
  - g2628.y -> g2629.u
  - g2629.y -> g2630.u
  - g2630.y -> g2631.u
  - g2631.y -> g2632.u
  - g2632.y -> g2633.u
  - g2633.y -> g2634.u
  - g2634.y -> g2635.u
  - g2635.y -> g2636.u
  - g2636.y -> g2637.u
  - g2637.y -> g2638.u
  - g2638.y -> g2639.u
  - g2639.y -> g2640.u
  - g2640.y -> g2641.u
  - g2641.y -> g2642.u
  - g2642.y -> g2643.u
  - g2643.y -> g2644.u
  - g2644.y -> g2645.u
  - g2645.y -> g2646.u
  - g2646.y -> g2647.u
  - g2647.y -> g2648.u
  - g2648.y -> g2649.u
  - g2649.y -> g2650.u
  - g2650.y -> g2651.u
  - g2651.y -> g2652.u
  - g2652.y -> g2653.u
  - g2653.y -> g2654.u
  - g2654.y -> g2655.u
  - g2655.y -> g2656.u
  - g2656.y -> g2657.u
  - g2657.y -> g2658.u
  - g2658.y -> g2659.u
  - g2659.y -> g2660.u
  - g2660.y -> g2661.u
  - g2661.y -> g2662.u
  - g2662.y -> g2663.u
  - g2663.y -> g2664.u
  - g2664.y -> g2665.u
  - g2665.y -> g2666.u
  - g2666.y -> g2667.u
  - g2667.y -> g2668.u
  - g2668.y -> g2669.u
  - g2669.y -> g2670.u
  - g2670.y -> g2671.u
  - g2671.y -> g2672.u
  - g2672.y -> g2673.u
  - g2673.y -> g2674.u
  - g2674.y -> g2675.u
  - g2675.y -> g2676.u
  - g2676.y -> g2677.u
  - g2677.y -> g2678.u
  - g2678.y -> g2679.u
  - g2679.y -> g2680.u
  - g2680.y -> g2681.u
  - g2681.y -> g2682.u
  - g2682.y -> g2683.u
  - g2683.y -> g2684.u
  - g2684.y -> g2685.u
  - g2685.y -> g2686.u
  - g2686.y -> g2687.u
  - g2687.y -> g2688.u
  - g2688.y -> g2689.u
  - g2689.y -> g2690.u
  - g2690.y -> g2691.u
  - g2691.y -> g2692.u
  - g2692.y -> g2693.u
  - g2693.y -> g2694.u
  - g2694.y -> g2695.u
  - g2695.y -> g2696.u
  - g2696.y -> g2697.u
  - g2697.y -> g2698.u
  - g2698.y -> g2699.u
  - g2699.y -> g2700.u
  - g2700.y -> g2701.u
  - g2701.y -> g2702.u
  - g2702.y -> g2703.u
  - g2703.y -> g2704.u
  - g2704.y -> g2705.u
  - g2705.y -> g2706.u
  - g2706.y -> g2707.u
  - g2707.y -> g2708.u
  - g2708.y -> g2709.u
  - g2709.y -> g2710.u
  - g2710.y -> g2711.u
  - g2711.y -> g2712.u
  - g2712.y -> g2713.u
  - g2713.y -> g2714.u
  - g2714.y -> g2715.u
  - g2715.y -> g2716.u
  - g2716.y -> g2717.u
  - g2717.y -> g2718.u
  - g2718.y -> g2719.u
  - g2719.y -> g2720.u
  - g2720.y -> g2721.u
  - g2721.y -> g2722.u
  - g2722.y -> g2723.u
  - g2723.y -> g2724.u
  - g2724.y -> g2725.u
  - g2725.y -> g2726.u
  - g2726.y -> g2727.u
  - g2727.y -> g2728.u
  - g2728.y -> g2729.u
  - g2729.y -> g2730.u
  - g2730.y -> g2731.u
  - g2731.y -> g2732.u
  - g2732.y -> g2733.u
  - g2733.y -> g2734.u
  - g2734.y -> g2735.u
  - g2735.y -> g2736.u
  - g2736.y -> g2737.u
  - g2737.y -> g2738.u
  - g2738.y -> g2739.u
  - g2739.y -> g2740.u
  - g2740.y -> g2741.u
  - g2741.y -> g2742.u
  - g2742.y -> g2743.u
  - g2743.y -> g2744.u
  - g2744.y -> g2745.u
  - g2745.y -> g2746.u
  - g2746.y -> g2747.u
  - g2747.y -> g2748.u
  - g2748.y -> g2749.u
  - g2749.y -> g2750.u
  - g2750.y -> g2751.u
  - g2751.y -> g2752.u
  - g2752.y -> g2753.u
  - g2753.y -> g2754.u
  - g2754.y -> g2755.u
  - g2755.y -> g2756.u
  - g2756.y -> g2757.u
  - g2757.y -> g2758.u
  - g2758.y -> g2759.u
  - g2759.y -> g2760.u
  - g2760.y -> g2761.u
  - g2761.y -> g2762.u
  - g2762.y -> g2763.u
  - g2763.y -> g2764.u
  - g2764.y -> g2765.u
  - g2765.y -> g2766.u
  - g2766.y -> g2767.u
  - g2767.y -> g2768.u
  - g2768.y -> g2769.u
  - g2769.y -> g2770.u
  - g2770.y -> g2771.u
  - g2771.y -> g2772.u
  - g2772.y -> g2773.u
  - g2773.y -> g2774.u
  - g2774.y -> g2775.u
  - g2775.y -> g2776.u
  - g2776.y -> g2777.u
  - g2777.y -> g2778.u
  - g2778.y -> g2779.u
  - g2779.y -> g2780.u
  - g2780.y -> g2781.u
  - g2781.y -> g2782.u
  - g2782.y -> g2783.u
  - g2783.y -> g2784.u
  - g2784.y -> g2785.u
  - g2785.y -> g2786.u
  - g2786.y -> g2787.u
  - g2787.y -> g2788.u
  - g2788.y -> g2789.u
  - g2789.y -> g2790.u
  - g2790.y -> g2791.u
  - g2791.y -> g2792.u
  - g2792.y -> g2793.u
  - g2793.y -> g2794.u
  - g2794.y -> g2795.u
  - g2795.y -> g2796.u
  - g2796.y -> g2797.u
  - g2797.y -> g2798.u
  - g2798.y -> g2799.u
  - g2799.y -> g2800.u
  - g2800.y -> g2801.u
  - g2801.y -> g2802.u
  - g2802.y -> g2803.u
  - g2803.y -> g2804.u
  - g2804.y -> g2805.u
  - g2805.y -> g2806.u
  - g2806.y -> g2807.u
  - g2807.y -> g2808.u
  - g2808.y -> g2809.u
  - g2809.y -> g2810.u
  - g2810.y -> g2811.u
  - g2811.y -> g2812.u
  - g2812.y -> g2813.u
  - g2813.y -> g2814.u
  - g2814.y -> g2815.u
  - g2815.y -> g2816.u
  - g2816.y -> g2817.u
  - g2817.y -> g2818.u
  - g2818.y -> g2819.u
  - g2819.y -> g2820.u
  - g2820.y -> g2821.u
  - g2821.y -> g2822.u
  - g2822.y -> g2823.u
  - g2823.y -> g2824.u
  - g2824.y -> g2825.u
  - g2825.y -> g2826.u
  - g2826.y -> g2827.u
  - g2827.y -> g2828.u
  - g2828.y -> g2829.u
  - g2829.y -> g2830.u
  - g2830.y -> g2831.u
  - g2831.y -> g2832.u
  - g2832.y -> g2833.u
  - g2833.y -> g2834.u
  - g2834.y -> g2835.u
  - g2835.y -> g2836.u
  - g2836.y -> g2837.u
  - g2837.y -> g2838.u
  - g2838.y -> g2839.u
  - g2839.y -> g2840.u
  - g2840.y -> g2841.u
  - g2841.y -> g2842.u
  - g2842.y -> g2843.u
  - g2843.y -> g2844.u
  - g2844.y -> g2845.u
  - g2845.y -> g2846.u
  - g2846.y -> g2847.u
  - g2847.y -> g2848.u
  - g2848.y -> g2849.u
  - g2849.y -> g2850.u
  - g2850.y -> g2851.u
  - g2851.y -> g2852.u
  - g2852.y -> g2853.u
  - g2853.y -> g2854.u
  - g2854.y -> g2855.u
  - g2855.y -> g2856.u
  - g2856.y -> g2857.u
  - g2857.y -> g2858.u
  - g2858.y -> g2859.u
  - g2859.y -> g2860.u
  - g2860.y -> g2861.u
  - g2861.y -> g2862.u
  - g2862.y -> g2863.u
  - g2863.y -> g2864.u
  - g2864.y -> g2865.u
  - g2865.y -> g2866.u
  - g2866.y -> g2867.u
  - g2867.y -> g2868.u
  - g2868.y -> g2869.u
  - g2869.y -> g2870.u
  - g2870.y -> g2871.u
  - g2871.y -> g2872.u
  - g2872.y -> g2873.u
  - g2873.y -> g2874.u
  - g2874.y -> g2875.u
  - g2875.y -> g2876.u
  - g2876.y -> g2877.u
  - g2877.y -> g2878.u
  - g2878.y -> g2879.u
  - g2879.y -> g2880.u
  - g2880.y -> g2881.u
  - g2881.y -> g2882.u
  - g2882.y -> g2883.u
  - g2883.y -> g2884.u
  - g2884.y -> g2885.u
  - g2885.y -> g2886.u
  - g2886.y -> g2887.u
  - g2887.y -> g2888.u
  - g2888.y -> g2889.u
  - g2889.y -> g2890.u
  - g2890.y -> g2891.u
  - g2891.y -> g2892.u
  - g2892.y -> g2893.u
  - g2893.y -> g2894.u
  - g2894.y -> g2895.u
  - g2895.y -> g2896.u
  - g2896.y -> g2897.u
  - g2897.y -> g2898.u
  - g2898.y -> g2899.u
  - g2899.y -> g2900.u
  - g2900.y -> g2901.u
  - g2901.y -> g2902.u
  - g2902.y -> g2903.u
  - g2903.y -> g2904.u
  - g2904.y -> g2905.u
  - g2905.y -> g2906.u
  - g2906.y -> g2907.u
  - g2907.y -> g2908.u
  - g2908.y -> g2909.u
  - g2909.y -> g2910.u
  - g2910.y -> g2911.u
  - g2911.y -> g2912.u
  - g2912.y -> g2913.u
  - g2913.y -> g2914.u
  - g2914.y -> g2915.u
  - g2915.y -> g2916.u
  - g2916.y -> g2917.u
  - g2917.y -> g2918.u
  - g2918.y -> g2919.u
  - g2919.y -> g2920.u
  - g2920.y -> g2921.u
  - g2921.y -> g2922.u
  - g2922.y -> g2923.u
  - g2923.y -> g2924.u
  - g2924.y -> g2925.u
  - g2925.y -> g2926.u
  - g2926.y -> g2927.u
  - g2927.y -> g2928.u
  - g2928.y -> g2929.u
  - g2929.y -> g2930.u
  - g2930.y -> g2931.u
  - g2931.y -> g2932.u
  - g2932.y -> g2933.u
  - g2933.y -> g2934.u
  - g2934.y -> g2935.u
  - g2935.y -> g2936.u
  - g2936.y -> g2937.u
  - g2937.y -> g2938.u
  - g2938.y -> g2939.u
  - g2939.y -> g2940.u
  - g2940.y -> g2941.u
  - g2941.y -> g2942.u
  - g2942.y -> g2943.u
  - g2943.y -> g2944.u
  - g2944.y -> g2945.u
  - g2945.y -> g2946.u
  - g2946.y -> g2947.u
  - g2947.y -> g2948.u
  - g2948.y -> g2949.u
  - g2949.y -> g2950.u
  - g2950.y -> g2951.u
  - g2951.y -> g2952.u
  - g2952.y -> g2953.u
  - g2953.y -> g2954.u
  - g2954.y -> g2955.u
  - g2955.y -> g2956.u
  - g2956.y -> g2957.u
  - g2957.y -> g2958.u
  - g2958.y -> g2959.u
  - g2959.y -> g2960.u
  - g2960.y -> g2961.u
  - g2961.y -> g2962.u
  - g2962.y -> g2963.u
  - g2963.y -> g2964.u
  - g2964.y -> g2965.u
  - g2965.y -> g2966.u
  - g2966.y -> g2967.u
  - g2967.y -> g2968.u
  - g2968.y -> g2969.u
  - g2969.y -> g2970.u
  - g2970.y -> g2971.u
  - g2971.y -> g2972.u
  - g2972.y -> g2973.u
  - g2973.y -> g2974.u
  - g2974.y -> g2975.u
  - g2975.y -> g2976.u
  - g2976.y -> g2977.u
  - g2977.y -> g2978.u
  - g2978.y -> g2979.u
  - g2979.y -> g2980.u
  - g2980.y -> g2981.u
  - g2981.y -> g2982.u
  - g2982.y -> g2983.u
  - g2983.y -> g2984.u
  - g2984.y -> g2985.u
  - g2985.y -> g2986.u
  - g2986.y -> g2987.u
  - g2987.y -> g2988.u
  - g2988.y -> g2989.u
  - g2989.y -> g2990.u
  - g2990.y -> g2991.u
  - g2991.y -> g2992.u
  - g2992.y -> g2993.u
  - g2993.y -> g2994.u
  - g2994.y -> g2995.u
  - g2995.y -> g2996.u
  - g2996.y -> g2997.u
  - g2997.y -> g2998.u
  - g2998.y -> g2999.u
  - g2999.y -> g3000.u
  - g3000.y -> g3001.u
  - g3001.y -> g3002.u
  - g3002.y -> g3003.u
  - g3003.y -> g3004.u
  - g3004.y -> g3005.u
  - g3005.y -> g3006.u
  - g3006.y -> g3007.u
  - g3007.y -> g3008.u
  - g3008.y -> g3009.u
  - g3009.y -> g3010.u
  - g3010.y -> g3011.u
  - g3011.y -> g3012.u
  - g3012.y -> g3013.u
  - g3013.y -> g3014.u
  - g3014.y -> g3015.u
  - g3015.y -> g3016.u
  - g3016.y -> g3017.u
  - g3017.y -> g3018.u
  - g3018.y -> g3019.u
  - g3019.y -> g3020.u
  - g3020.y -> g3021.u
  - g3021.y -> g3022.u
  - g3022.y -> g3023.u
  - g3023.y -> g3024.u
  - g3024.y -> g3025.u
  - g3025.y -> g3026.u
  - g3026.y -> g3027.u
  - g3027.y -> g3028.u
  - g3028.y -> g3029.u
  - g3029.y -> g3030.u
  - g3030.y -> g3031.u
  - g3031.y -> g3032.u
  - g3032.y -> g3033.u
  - g3033.y -> g3034.u
  - g3034.y -> g3035.u
  - g3035.y -> g3036.u
  - g3036.y -> g3037.u
  - g3037.y -> g3038.u
  - g3038.y -> g3039.u
  - g3039.y -> g3040.u
  - g3040.y -> g3041.u
  - g3041.y -> g3042.u
  - g3042.y -> g3043.u
  - g3043.y -> g3044.u
  - g3044.y -> g3045.u
  - g3045.y -> g3046.u
  - g3046.y -> g3047.u
  - g3047.y -> g3048.u
  - g3048.y -> g3049.u
  - g3049.y -> g3050.u
  - g3050.y -> g3051.u
  - g3051.y -> g3052.u
  - g3052.y -> g3053.u
  - g3053.y -> g3054.u
  - g3054.y -> g3055.u
  - g3055.y -> g3056.u
  - g3056.y -> g3057.u
  - g3057.y -> g3058.u
  - g3058.y -> g3059.u
  - g3059.y -> g3060.u
  - g3060.y -> g3061.u
  - g3061.y -> g3062.u
  - g3062.y -> g3063.u
  - g3063.y -> g3064.u
  - g3064.y -> g3065.u
  - g3065.y -> g3066.u
  - g3066.y -> g3067.u
  - g3067.y -> g3068.u
  - g3068.y -> g3069.u
  - g3069.y -> g3070.u
  - g3070.y -> g3071.u
  - g3071.y -> g3072.u
  - g3072.y -> g3073.u
  - g3073.y -> g3074.u
  - g3074.y -> g3075.u
  - g3075.y -> g3076.u
  - g3076.y -> g3077.u
  - g3077.y -> g3078.u
  - g3078.y -> g3079.u
  - g3079.y -> g3080.u
  - g3080.y -> g3081.u
  - g3081.y -> g3082.u
  - g3082.y -> g3083.u
  - g3083.y -> g3084.u
  - g3084.y -> g3085.u
  - g3085.y -> g3086.u
  - g3086.y -> g3087.u
  - g3087.y -> g3088.u
  - g3088.y -> g3089.u
  - g3089.y -> g3090.u
  - g3090.y -> g3091.u
  - g3091.y -> g3092.u
  - g3092.y -> g3093.u
  - g3093.y -> g3094.u
  - g3094.y -> g3095.u
  - g3095.y -> g3096.u
  - g3096.y -> g3097.u
  - g3097.y -> g3098.u
  - g3098.y -> g3099.u
  - g3099.y -> g3100.u
  - g3100.y -> g3101.u
  - g3101.y -> g3102.u
  - g3102.y -> g3103.u
  - g3103.y -> g3104.u
  - g3104.y -> g3105.u
  - g3105.y -> g3106.u
  - g3106.y -> g3107.u
  - g3107.y -> g3108.u
  - g3108.y -> g3109.u
  - g3109.y -> g3110.u
  - g3110.y -> g3111.u
  - g3111.y -> g3112.u
  - g3112.y -> g3113.u
  - g3113.y -> g3114.u
  - g3114.y -> g3115.u
  - g3115.y -> g3116.u
  - g3116.y -> g3117.u
  - g3117.y -> g3118.u
  - g3118.y -> g3119.u
  - g3119.y -> g3120.u
  - g3120.y -> g3121.u
  - g3121.y -> g3122.u
  - g3122.y -> g3123.u
  - g3123.y -> g3124.u
  - g3124.y -> g3125.u
  - g3125.y -> g3126.u
  - g3126.y -> g3127.u
  - g3127.y -> g3128.u
  - g3128.y -> g3129.u
  - g3129.y -> g3130.u
  - g3130.y -> g3131.u
  - g3131.y -> g3132.u
  - g3132.y -> g3133.u
  - g3133.y -> g3134.u
  - g3134.y -> g3135.u
  - g3135.y -> g3136.u
  - g3136.y -> g3137.u
  - g3137.y -> g3138.u
  - g3138.y -> g3139.u
  - g3139.y -> g3140.u
  - g3140.y -> g3141.u
  - g3141.y -> g3142.u
  - g3142.y -> g3143.u
  - g3143.y -> g3144.u
  - g3144.y -> g3145.u
  - g3145.y -> g3146.u
  - g3146.y -> g3147.u
  - g3147.y -> g3148.u
  - g3148.y -> g3149.u
  - g3149.y -> g3150.u
  - g3150.y -> g3151.u
  - g3151.y -> g3152.u
  - g3152.y -> g3153.u
  - g3153.y -> g3154.u
  - g3154.y -> g3155.u
  - g3155.y -> g3156.u
  - g3156.y -> g3157.u
  - g3157.y -> g3158.u
  - g3158.y -> g3159.u
  - g3159.y -> g3160.u
  - g3160.y -> g3161.u
  - g3161.y -> g3162.u
  - g3162.y -> g3163.u
  - g3163.y -> g3164.u
  - g3164.y -> g3165.u
  - g3165.y -> g3166.u
  - g3166.y -> g3167.u
  - g3167.y -> g3168.u
  - g3168.y -> g3169.u
  - g3169.y -> g3170.u
  - g3170.y -> g3171.u
  - g3171.y -> g3172.u
  - g3172.y -> g3173.u
  - g3173.y -> g3174.u
  - g3174.y -> g3175.u
  - g3175.y -> g3176.u
  - g3176.y -> g3177.u
  - g3177.y -> g3178.u
  - g3178.y -> g3179.u
  - g3179.y -> g3180.u
  - g3180.y -> g3181.u
  - g3181.y -> g3182.u
  - g3182.y -> g3183.u
  - g3183.y -> g3184.u
  - g3184.y -> g3185.u
  - g3185.y -> g3186.u
  - g3186.y -> g3187.u
  - g3187.y -> g3188.u
  - g3188.y -> g3189.u
  - g3189.y -> g3190.u
  - g3190.y -> g3191.u
  - g3191.y -> g3192.u
  - g3192.y -> g3193.u
  - g3193.y -> g3194.u
  - g3194.y -> g3195.u
  - g3195.y -> g3196.u
  - g3196.y -> g3197.u
  - g3197.y -> g3198.u
  - g3198.y -> g3199.u
  - g3199.y -> g3200.u
  - g3200.y -> g3201.u
  - g3201.y -> g3202.u
  - g3202.y -> g3203.u
  - g3203.y -> g3204.u
  - g3204.y -> g3205.u
  - g3205.y -> g3206.u
  - g3206.y -> g3207.u
  - g3207.y -> g3208.u
  - g3208.y -> g3209.u
  - g3209.y -> g3210.u
  - g3210.y -> g3211.u
  - g3211.y -> g3212.u
  - g3212.y -> g3213.u
  - g3213.y -> g3214.u
  - g3214.y -> g3215.u
  - g3215.y -> g3216.u
  - g3216.y -> g3217.u
  - g3217.y -> g3218.u
  - g3218.y -> g3219.u
  - g3219.y -> g3220.u
  - g3220.y -> g3221.u
  - g3221.y -> g3222.u
  - g3222.y -> g3223.u
  - g3223.y -> g3224.u
  - g3224.y -> g3225.u
  - g3225.y -> g3226.u
  - g3226.y -> g3227.u
  - g3227.y -> g3228.u
  - g3228.y -> g3229.u
  - g3229.y -> g3230.u
  - g3230.y -> g3231.u
  - g3231.y -> g3232.u
  - g3232.y -> g3233.u
  - g3233.y -> g3234.u
  - g3234.y -> g3235.u
  - g3235.y -> g3236.u
  - g3236.y -> g3237.u
  - g3237.y -> g3238.u
  - g3238.y -> g3239.u
  - g3239.y -> g3240.u
  - g3240.y -> g3241.u
  - g3241.y -> g3242.u
  - g3242.y -> g3243.u
  - g3243.y -> g3244.u
  - g3244.y -> g3245.u
  - g3245.y -> g3246.u
  - g3246.y -> g3247.u
  - g3247.y -> g3248.u
  - g3248.y -> g3249.u
  - g3249.y -> g3250.u
  - g3250.y -> g3251.u
  - g3251.y -> g3252.u
  - g3252.y -> g3253.u
  - g3253.y -> g3254.u
  - g3254.y -> g3255.u
  - g3255.y -> g3256.u
  - g3256.y -> g3257.u
  - g3257.y -> g3258.u
  - g3258.y -> g3259.u
  - g3259.y -> g3260.u
  - g3260.y -> g3261.u
  - g3261.y -> g3262.u
  - g3262.y -> g3263.u
  - g3263.y -> g3264.u
  - g3264.y -> g3265.u
  - g3265.y -> g3266.u
  - g3266.y -> g3267.u
  - g3267.y -> g3268.u
  - g3268.y -> g3269.u
  - g3269.y -> g3270.u
  - g3270.y -> g3271.u
  - g3271.y -> g3272.u
  - g3272.y -> g3273.u
  - g3273.y -> g3274.u
  - g3274.y -> g3275.u
  - g3275.y -> g3276.u
  - g3276.y -> g3277.u
  - g3277.y -> g3278.u
  - g3278.y -> g3279.u
  - g3279.y -> g3280.u
  - g3280.y -> g3281.u
  - g3281.y -> g3282.u
  - g3282.y -> g3283.u
  - g3283.y -> g3284.u
  - g3284.y -> g3285.u
  - g3285.y -> g3286.u
  - g3286.y -> g3287.u
  - g3287.y -> g3288.u
  - g3288.y -> g3289.u
  - g3289.y -> g3290.u
  - g3290.y -> g3291.u
  - g3291.y -> g3292.u
  - g3292.y -> g3293.u
  - g3293.y -> g3294.u
  - g3294.y -> g3295.u
  - g3295.y -> g3296.u
  - g3296.y -> g3297.u
  - g3297.y -> g3298.u
  - g3298.y -> g3299.u
  - g3299.y -> g3300.u
  - g3300.y -> g3301.u
  - g3301.y -> g3302.u
  - g3302.y -> g3303.u
  - g3303.y -> g3304.u
  - g3304.y -> g3305.u
  - g3305.y -> g3306.u
  - g3306.y -> g3307.u
  - g3307.y -> g3308.u
  - g3308.y -> g3309.u
  - g3309.y -> g3310.u
  - g3310.y -> g3311.u
  - g3311.y -> g3312.u
  - g3312.y -> g3313.u
  - g3313.y -> g3314.u
  - g3314.y -> g3315.u
  - g3315.y -> g3316.u
  - g3316.y -> g3317.u
  - g3317.y -> g3318.u
  - g3318.y -> g3319.u
  - g3319.y -> g3320.u
  - g3320.y -> g3321.u
  - g3321.y -> g3322.u
  - g3322.y -> g3323.u
  - g3323.y -> g3324.u
  - g3324.y -> g3325.u
  - g3325.y -> g3326.u
  - g3326.y -> g3327.u
  - g3327.y -> g3328.u
  - g3328.y -> g3329.u
  - g3329.y -> g3330.u
  - g3330.y -> g3331.u
  - g3331.y -> g3332.u
  - g3332.y -> g3333.u
  - g3333.y -> g3334.u
  - g3334.y -> g3335.u
  - g3335.y -> g3336.u
  - g3336.y -> g3337.u
  - g3337.y -> g3338.u
  - g3338.y -> g3339.u
  - g3339.y -> g3340.u
  - g3340.y -> g3341.u
  - g3341.y -> g3342.u
  - g3342.y -> g3343.u
  - g3343.y -> g3344.u
  - g3344.y -> g3345.u
  - g3345.y -> g3346.u
  - g3346.y -> g3347.u
  - g3347.y -> g3348.u
  - g3348.y -> g3349.u
  - g3349.y -> g3350.u
  - g3350.y -> g3351.u
  - g3351.y -> g3352.u
  - g3352.y -> g3353.u
  - g3353.y -> g3354.u
  - g3354.y -> g3355.u
  - g3355.y -> g3356.u
  - g3356.y -> g3357.u
  - g3357.y -> g3358.u
  - g3358.y -> g3359.u
  - g3359.y -> g3360.u
  - g3360.y -> g3361.u
  - g3361.y -> g3362.u
  - g3362.y -> g3363.u
  - g3363.y -> g3364.u
  - g3364.y -> g3365.u
  - g3365.y -> g3366.u
  - g3366.y -> g3367.u
  - g3367.y -> g3368.u
  - g3368.y -> g3369.u
  - g3369.y -> g3370.u
  - g3370.y -> g3371.u
  - g3371.y -> g3372.u
  - g3372.y -> g3373.u
  - g3373.y -> g3374.u
  - g3374.y -> g3375.u
  - g3375.y -> g3376.u
  - g3376.y -> g3377.u
  - g3377.y -> g3378.u
  - g3378.y -> g3379.u
  - g3379.y -> g3380.u
  - g3380.y -> g3381.u
  - g3381.y -> g3382.u
  - g3382.y -> g3383.u
  - g3383.y -> g3384.u
  - g3384.y -> g3385.u
  - g3385.y -> g3386.u
  - g3386.y -> g3387.u
  - g3387.y -> g3388.u
  - g3388.y -> g3389.u
  - g3389.y -> g3390.u
  - g3390.y -> g3391.u
  - g3391.y -> g3392.u
  - g3392.y -> g3393.u
  - g3393.y -> g3394.u
  - g3394.y -> g3395.u
  - g3395.y -> g3396.u
  - g3396.y -> g3397.u
  - g3397.y -> g3398.u
  - g3398.y -> g3399.u
  - g3399.y -> g3400.u
  - g3400.y -> g3401.u
  - g3401.y -> g3402.u
  - g3402.y -> g3403.u
  - g3403.y -> g3404.u
  - g3404.y -> g3405.u
  - g3405.y -> g3406.u
  - g3406.y -> g3407.u
  - g3407.y -> g3408.u
  - g3408.y -> g3409.u
  - g3409.y -> g3410.u
  - g3410.y -> g3411.u
  - g3411.y -> g3412.u
  - g3412.y -> g3413.u
  - g3413.y -> g3414.u
  - g3414.y -> g3415.u
  - g3415.y -> g3416.u
  - g3416.y -> g3417.u
  - g3417.y -> g3418.u
  - g3418.y -> g3419.u
  - g3419.y -> g3420.u
  - g3420.y -> g3421.u
  - g3421.y -> g3422.u
  - g3422.y -> g3423.u
  - g3423.y -> g3424.u
  - g3424.y -> g3425.u
  - g3425.y -> g3426.u
  - g3426.y -> g3427.u
  - g3427.y -> g3428.u
  - g3428.y -> g3429.u
  - g3429.y -> g3430.u
  - g3430.y -> g3431.u
  - g3431.y -> g3432.u
  - g3432.y -> g3433.u
  - g3433.y -> g3434.u
  - g3434.y -> g3435.u
  - g3435.y -> g3436.u
  - g3436.y -> g3437.u
  - g3437.y -> g3438.u
  - g3438.y -> g3439.u
  - g3439.y -> g3440.u
  - g3440.y -> g3441.u
  - g3441.y -> g3442.u
  - g3442.y -> g3443.u
  - g3443.y -> g3444.u
  - g3444.y -> g3445.u
  - g3445.y -> g3446.u
  - g3446.y -> g3447.u
  - g3447.y -> g3448.u
  - g3448.y -> g3449.u
  - g3449.y -> g3450.u
  - g3450.y -> g3451.u
  - g3451.y -> g3452.u
  - g3452.y -> g3453.u
  - g3453.y -> g3454.u
  - g3454.y -> g3455.u
  - g3455.y -> g3456.u
  - g3456.y -> g3457.u
  - g3457.y -> g3458.u
  - g3458.y -> g3459.u
  - g3459.y -> g3460.u
  - g3460.y -> g3461.u
  - g3461.y -> g3462.u
  - g3462.y -> g3463.u
  - g3463.y -> g3464.u
  - g3464.y -> g3465.u
  - g3465.y -> g3466.u
  - g3466.y -> g3467.u
  - g3467.y -> g3468.u
  - g3468.y -> g3469.u
  - g3469.y -> g3470.u
  - g3470.y -> g3471.u
  - g3471.y -> g3472.u
  - g3472.y -> g3473.u
  - g3473.y -> g3474.u
  - g3474.y -> g3475.u
  - g3475.y -> g3476.u
  - g3476.y -> g3477.u
  - g3477.y -> g3478.u
  - g3478.y -> g3479.u
  - g3479.y -> g3480.u
  - g3480.y -> g3481.u
  - g3481.y -> g3482.u
  - g3482.y -> g3483.u
  - g3483.y -> g3484.u
  - g3484.y -> g3485.u
  - g3485.y -> g3486.u
  - g3486.y -> g3487.u
  - g3487.y -> g3488.u
  - g3488.y -> g3489.u
  - g3489.y -> g3490.u
  - g3490.y -> g3491.u
  - g3491.y -> g3492.u
  - g3492.y -> g3493.u
  - g3493.y -> g3494.u
  - g3494.y -> g3495.u
  - g3495.y -> g3496.u
  - g3496.y -> g3497.u
  - g3497.y -> g3498.u
  - g3498.y -> g3499.u
  - g3499.y -> g3500.u
  - g3500.y -> g3501.u
  - g3501.y -> g3502.u
  - g3502.y -> g3503.u
  - g3503.y -> g3504.u
  - g3504.y -> g3505.u
  - g3505.y -> g3506.u
  - g3506.y -> g3507.u
  - g3507.y -> g3508.u
  - g3508.y -> g3509.u
  - g3509.y -> g3510.u
  - g3510.y -> g3511.u
  - g3511.y -> g3512.u
  - g3512.y -> g3513.u
  - g3513.y -> g3514.u
  - g3514.y -> g3515.u
  - g3515.y -> g3516.u
  - g3516.y -> g3517.u
  - g3517.y -> g3518.u
  - g3518.y -> g3519.u
  - g3519.y -> g3520.u
  - g3520.y -> g3521.u
  - g3521.y -> g3522.u
  - g3522.y -> g3523.u
  - g3523.y -> g3524.u
  - g3524.y -> g3525.u
  - g3525.y -> g3526.u
  - g3526.y -> g3527.u
  - g3527.y -> g3528.u
  - g3528.y -> g3529.u
  - g3529.y -> g3530.u
  - g3530.y -> g3531.u
  - g3531.y -> g3532.u
  - g3532.y -> g3533.u
  - g3533.y -> g3534.u
  - g3534.y -> g3535.u
  - g3535.y -> g3536.u
  - g3536.y -> g3537.u
  - g3537.y -> g3538.u
  - g3538.y -> g3539.u
  - g3539.y -> g3540.u
  - g3540.y -> g3541.u
  - g3541.y -> g3542.u
  - g3542.y -> g3543.u
  - g3543.y -> g3544.u
  - g3544.y -> g3545.u
  - g3545.y -> g3546.u
  - g3546.y -> g3547.u
  - g3547.y -> g3548.u
  - g3548.y -> g3549.u
  - g3549.y -> g3550.u
  - g3550.y -> g3551.u
  - g3551.y -> g3552.u
  - g3552.y -> g3553.u
  - g3553.y -> g3554.u
  - g3554.y -> g3555.u
  - g3555.y -> g3556.u
  - g3556.y -> g3557.u
  - g3557.y -> g3558.u
  - g3558.y -> g3559.u
  - g3559.y -> g3560.u
  - g3560.y -> g3561.u
  - g3561.y -> g3562.u
  - g3562.y -> g3563.u
  - g3563.y -> g3564.u
  - g3564.y -> g3565.u
  - g3565.y -> g3566.u
  - g3566.y -> g3567.u
  - g3567.y -> g3568.u
  - g3568.y -> g3569.u
  - g3569.y -> g3570.u
  - g3570.y -> g3571.u
  - g3571.y -> g3572.u
  - g3572.y -> g3573.u
  - g3573.y -> g3574.u
  - g3574.y -> g3575.u
  - g3575.y -> g3576.u
  - g3576.y -> g3577.u
  - g3577.y -> g3578.u
  - g3578.y -> g3579.u
  - g3579.y -> g3580.u
  - g3580.y -> g3581.u
  - g3581.y -> g3582.u
  - g3582.y -> g3583.u
  - g3583.y -> g3584.u
  - g3584.y -> g3585.u
  - g3585.y -> g3586.u
  - g3586.y -> g3587.u
  - g3587.y -> g3588.u
  - g3588.y -> g3589.u
  - g3589.y -> g3590.u
  - g3590.y -> g3591.u
  - g3591.y -> g3592.u
  - g3592.y -> g3593.u
  - g3593.y -> g3594.u
  - g3594.y -> g3595.u
  - g3595.y -> g3596.u
  - g3596.y -> g3597.u
  - g3597.y -> g3598.u
  - g3598.y -> g3599.u
  - g3599.y -> g3600.u
  - g3600.y -> g3601.u
  - g3601.y -> g3602.u
  - g3602.y -> g3603.u
  - g3603.y -> g3604.u
  - g3604.y -> g3605.u
  - g3605.y -> g3606.u
  - g3606.y -> g3607.u
  - g3607.y -> g3608.u
  - g3608.y -> g3609.u
  - g3609.y -> g3610.u
  - g3610.y -> g3611.u
  - g3611.y -> g3612.u
  - g3612.y -> g3613.u
  - g3613.y -> g3614.u
  - g3614.y -> g3615.u
  - g3615.y -> g3616.u
  - g3616.y -> g3617.u
  - g3617.y -> g3618.u
  - g3618.y -> g3619.u
  - g3619.y -> g3620.u
  - g3620.y -> g3621.u
  - g3621.y -> g3622.u
  - g3622.y -> g3623.u
  - g3623.y -> g3624.u
  - g3624.y -> g3625.u
  - g3625.y -> g3626.u
  - g3626.y -> g3627.u
  - g3627.y -> g3628.u
  - g3628.y -> g3629.u
  - g3629.y -> g3630.u
  - g3630.y -> g3631.u
  - g3631.y -> g3632.u
  - g3632.y -> g3633.u
  - g3633.y -> g3634.u
  - g3634.y -> g3635.u
  - g3635.y -> g3636.u
  - g3636.y -> g3637.u
  - g3637.y -> g3638.u
  - g3638.y -> g3639.u
  - g3639.y -> g3640.u
  - g3640.y -> g3641.u
  - g3641.y -> g3642.u
  - g3642.y -> g3643.u
  - g3643.y -> g3644.u
  - g3644.y -> g3645.u
  - g3645.y -> g3646.u
  - g3646.y -> g3647.u
  - g3647.y -> g3648.u
  - g3648.y -> g3649.u
  - g3649.y -> g3650.u
  - g3650.y -> g3651.u
  - g3651.y -> g3652.u
  - g3652.y -> g3653.u
  - g3653.y -> g3654.u
  - g3654.y -> g3655.u
  - g3655.y -> g3656.u
  - g3656.y -> g3657.u
  - g3657.y -> g3658.u
  - g3658.y -> g3659.u
  - g3659.y -> g3660.u
  - g3660.y -> g3661.u
  - g3661.y -> g3662.u
  - g3662.y -> g3663.u
  - g3663.y -> g3664.u
  - g3664.y -> g3665.u
  - g3665.y -> g3666.u
  - g3666.y -> g3667.u
  - g3667.y -> g3668.u
  - g3668.y -> g3669.u
  - g3669.y -> g3670.u
  - g3670.y -> g3671.u
  - g3671.y -> g3672.u
  - g3672.y -> g3673.u
  - g3673.y -> g3674.u
  - g3674.y -> g3675.u
  - g3675.y -> g3676.u
  - g3676.y -> g3677.u
  - g3677.y -> g3678.u
  - g3678.y -> g3679.u
  - g3679.y -> g3680.u
  - g3680.y -> g3681.u
  - g3681.y -> g3682.u
  - g3682.y -> g3683.u
  - g3683.y -> g3684.u
  - g3684.y -> g3685.u
  - g3685.y -> g3686.u
  - g3686.y -> g3687.u
  - g3687.y -> g3688.u
  - g3688.y -> g3689.u
  - g3689.y -> g3690.u
  - g3690.y -> g3691.u
  - g3691.y -> g3692.u
  - g3692.y -> g3693.u
  - g3693.y -> g3694.u
  - g3694.y -> g3695.u
  - g3695.y -> g3696.u
  - g3696.y -> g3697.u
  - g3697.y -> g3698.u
  - g3698.y -> g3699.u
  - g3699.y -> g3700.u
  - g3700.y -> g3701.u
  - g3701.y -> g3702.u
  - g3702.y -> g3703.u
  - g3703.y -> g3704.u
  - g3704.y -> g3705.u
  - g3705.y -> g3706.u
  - g3706.y -> g3707.u
  - g3707.y -> g3708.u
  - g3708.y -> g3709.u
  - g3709.y -> g3710.u
  - g3710.y -> g3711.u
  - g3711.y -> g3712.u
  - g3712.y -> g3713.u
  - g3713.y -> g3714.u
  - g3714.y -> g3715.u
  - g3715.y -> g3716.u
  - g3716.y -> g3717.u
  - g3717.y -> g3718.u
  - g3718.y -> g3719.u
  - g3719.y -> g3720.u
  - g3720.y -> g3721.u
  - g3721.y -> g3722.u
  - g3722.y -> g3723.u
  - g3723.y -> g3724.u
  - g3724.y -> g3725.u
  - g3725.y -> g3726.u
  - g3726.y -> g3727.u
  - g3727.y -> g3728.u
  - g3728.y -> g3729.u
  - g3729.y -> g3730.u
  - g3730.y -> g3731.u
  - g3731.y -> g3732.u
  - g3732.y -> g3733.u
  - g3733.y -> g3734.u
  - g3734.y -> g3735.u
  - g3735.y -> g3736.u
  - g3736.y -> g3737.u
  - g3737.y -> g3738.u
  - g3738.y -> g3739.u
  - g3739.y -> g3740.u
  - g3740.y -> g3741.u
  - g3741.y -> g3742.u
  - g3742.y -> g3743.u
  - g3743.y -> g3744.u
  - g3744.y -> g3745.u
  - g3745.y -> g3746.u
  - g3746.y -> g3747.u
  - g3747.y -> g3748.u
  - g3748.y -> g3749.u
  - g3749.y -> g3750.u
  - g3750.y -> g3751.u
  - g3751.y -> g3752.u
  - g3752.y -> g3753.u
  - g3753.y -> g3754.u
  - g3754.y -> g3755.u
  - g3755.y -> g3756.u
  - g3756.y -> g3757.u
  - g3757.y -> g3758.u
  - g3758.y -> g3759.u
  - g3759.y -> g3760.u
  - g3760.y -> g3761.u
  - g3761.y -> g3762.u
  - g3762.y -> g3763.u
  - g3763.y -> g3764.u
  - g3764.y -> g3765.u
  - g3765.y -> g3766.u
  - g3766.y -> g3767.u
  - g3767.y -> g3768.u
  - g3768.y -> g3769.u
  - g3769.y -> g3770.u
  - g3770.y -> g3771.u
  - g3771.y -> g3772.u
  - g3772.y -> g3773.u
  - g3773.y -> g3774.u
  - g3774.y -> g3775.u
  - g3775.y -> g3776.u
  - g3776.y -> g3777.u
  - g3777.y -> g3778.u
  - g3778.y -> g3779.u
  - g3779.y -> g3780.u
  - g3780.y -> g3781.u
  - g3781.y -> g3782.u
  - g3782.y -> g3783.u
  - g3783.y -> g3784.u
  - g3784.y -> g3785.u
  - g3785.y -> g3786.u
  - g3786.y -> g3787.u
  - g3787.y -> g3788.u
  - g3788.y -> g3789.u
  - g3789.y -> g3790.u
  - g3790.y -> g3791.u
  - g3791.y -> g3792.u
  - g3792.y -> g3793.u
  - g3793.y -> g3794.u
  - g3794.y -> g3795.u
  - g3795.y -> g3796.u
  - g3796.y -> g3797.u
  - g3797.y -> g3798.u
  - g3798.y -> g3799.u
  - g3799.y -> g3800.u
  - g3800.y -> g3801.u
  - g3801.y -> g3802.u
  - g3802.y -> g3803.u
  - g3803.y -> g3804.u
  - g3804.y -> g3805.u
  - g3805.y -> g3806.u
  - g3806.y -> g3807.u
  - g3807.y -> g3808.u
  - g3808.y -> g3809.u
  - g3809.y -> g3810.u
  - g3810.y -> g3811.u
  - g3811.y -> g3812.u
  - g3812.y -> g3813.u
  - g3813.y -> g3814.u
  - g3814.y -> g3815.u
  - g3815.y -> g3816.u
  - g3816.y -> g3817.u
  - g3817.y -> g3818.u
  - g3818.y -> g3819.u
  - g3819.y -> g3820.u
  - g3820.y -> g3821.u
  - g3821.y -> g3822.u
  - g3822.y -> g3823.u
  - g3823.y -> g3824.u
  - g3824.y -> g3825.u
  - g3825.y -> g3826.u
  - g3826.y -> g3827.u
  - g3827.y -> g3828.u
  - g3828.y -> g3829.u
  - g3829.y -> g3830.u
  - g3830.y -> g3831.u
  - g3831.y -> g3832.u
  - g3832.y -> g3833.u
  - g3833.y -> g3834.u
  - g3834.y -> g3835.u
  - g3835.y -> g3836.u
  - g3836.y -> g3837.u
  - g3837.y -> g3838.u
  - g3838.y -> g3839.u
  - g3839.y -> g3840.u
  - g3840.y -> g3841.u
  - g3841.y -> g3842.u
  - g3842.y -> g3843.u
  - g3843.y -> g3844.u
  - g3844.y -> g3845.u
  - g3845.y -> g3846.u
  - g3846.y -> g3847.u
  - g3847.y -> g3848.u
  - g3848.y -> g3849.u
  - g3849.y -> g3850.u
  - g3850.y -> g3851.u
  - g3851.y -> g3852.u
  - g3852.y -> g3853.u
  - g3853.y -> g3854.u
  - g3854.y -> g3855.u
  - g3855.y -> g3856.u
  - g3856.y -> g3857.u
  - g3857.y -> g3858.u
  - g3858.y -> g3859.u
  - g3859.y -> g3860.u
  - g3860.y -> g3861.u
  - g3861.y -> g3862.u
  - g3862.y -> g3863.u
  - g3863.y -> g3864.u
  - g3864.y -> g3865.u
  - g3865.y -> g3866.u
  - g3866.y -> g3867.u
  - g3867.y -> g3868.u
  - g3868.y -> g3869.u
  - g3869.y -> g3870.u
  - g3870.y -> g3871.u
  - g3871.y -> g3872.u
  - g3872.y -> g3873.u
  - g3873.y -> g3874.u
  - g3874.y -> g3875.u
  - g3875.y -> g3876.u
  - g3876.y -> g3877.u
  - g3877.y -> g3878.u
  - g3878.y -> g3879.u
  - g3879.y -> g3880.u
  - g3880.y -> g3881.u
  - g3881.y -> g3882.u
  - g3882.y -> g3883.u
  - g3883.y -> g3884.u
  - g3884.y -> g3885.u
  - g3885.y -> g3886.u
  - g3886.y -> g3887.u
  - g3887.y -> g3888.u
  - g3888.y -> g3889.u
  - g3889.y -> g3890.u
  - g3890.y -> g3891.u
  - g3891.y -> g3892.u
  - g3892.y -> g3893.u
  - g3893.y -> g3894.u
  - g3894.y -> g3895.u
  - g3895.y -> g3896.u
  - g3896.y -> g3897.u
  - g3897.y -> g3898.u
  - g3898.y -> g3899.u
  - g3899.y -> g3900.u
  - g3900.y -> g3901.u
  - g3901.y -> g3902.u
  - g3902.y -> g3903.u
  - g3903.y -> g3904.u
  - g3904.y -> g3905.u
  - g3905.y -> g3906.u
  - g3906.y -> g3907.u
  - g3907.y -> g3908.u
  - g3908.y -> g3909.u
  - g3909.y -> g3910.u
  - g3910.y -> g3911.u
  - g3911.y -> g3912.u
  - g3912.y -> g3913.u
  - g3913.y -> g3914.u
  - g3914.y -> g3915.u
  - g3915.y -> g3916.u
  - g3916.y -> g3917.u
  - g3917.y -> g3918.u
  - g3918.y -> g3919.u
  - g3919.y -> g3920.u
  - g3920.y -> g3921.u
  - g3921.y -> g3922.u
  - g3922.y -> g3923.u
  - g3923.y -> g3924.u
  - g3924.y -> g3925.u
  - g3925.y -> g3926.u
  - g3926.y -> g3927.u
  - g3927.y -> g3928.u
  - g3928.y -> g3929.u
  - g3929.y -> g3930.u
  - g3930.y -> g3931.u
  - g3931.y -> g3932.u
  - g3932.y -> g3933.u
  - g3933.y -> g3934.u
  - g3934.y -> g3935.u
  - g3935.y -> g3936.u
  - g3936.y -> g3937.u
  - g3937.y -> g3938.u
  - g3938.y -> g3939.u
  - g3939.y -> g3940.u
  - g3940.y -> g3941.u
  - g3941.y -> g3942.u
  - g3942.y -> g3943.u
  - g3943.y -> g3944.u
  - g3944.y -> g3945.u
  - g3945.y -> g3946.u
  - g3946.y -> g3947.u
  - g3947.y -> g3948.u
  - g3948.y -> g3949.u
  - g3949.y -> g3950.u
  - g3950.y -> g3951.u
  - g3951.y -> g3952.u
  - g3952.y -> g3953.u
  - g3953.y -> g3954.u
  - g3954.y -> g3955.u
  - g3955.y -> g3956.u
  - g3956.y -> g3957.u
  - g3957.y -> g3958.u
  - g3958.y -> g3959.u
  - g3959.y -> g3960.u
  - g3960.y -> g3961.u
  - g3961.y -> g3962.u
  - g3962.y -> g3963.u
  - g3963.y -> g3964.u
  - g3964.y -> g3965.u
  - g3965.y -> g3966.u
  - g3966.y -> g3967.u
  - g3967.y -> g3968.u
  - g3968.y -> g3969.u
  - g3969.y -> g3970.u
  - g3970.y -> g3971.u
  - g3971.y -> g3972.u
  - g3972.y -> g3973.u
  - g3973.y -> g3974.u
  - g3974.y -> g3975.u
  - g3975.y -> g3976.u
  - g3976.y -> g3977.u
  - g3977.y -> g3978.u
  - g3978.y -> g3979.u
  - g3979.y -> g3980.u
  - g3980.y -> g3981.u
  - g3981.y -> g3982.u
  - g3982.y -> g3983.u
  - g3983.y -> g3984.u
  - g3984.y -> g3985.u
  - g3985.y -> g3986.u
  - g3986.y -> g3987.u
  - g3987.y -> g3988.u
  - g3988.y -> g3989.u
  - g3989.y -> g3990.u
  - g3990.y -> g3991.u
  - g3991.y -> g3992.u
  - g3992.y -> g3993.u
  - g3993.y -> g3994.u
  - g3994.y -> g3995.u
  - g3995.y -> g3996.u
  - g3996.y -> g3997.u
  - g3997.y -> lag.u
simulation: {t_end: 0.01, dt: 0.001}
outputs: {log: [lag.y]}
