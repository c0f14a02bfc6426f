10 DIM A$[20],B$[30],C$[5],D$[72]
20 A$="HELLO WORLD"
30 B$="0123456789ABCDEF"
40 C$="XY"
50 D$=""
60 PRINT D$[1];"|";LEN(B$);POS(B$,A$[2,3])
70 C$=A$[3*1]
80 B$[3*1,3*1]=B$[2]
90 IF C$[5,1.5]=D$ THEN 95
95 PRINT "T95"
105 A$[1,7]="9B+- -"
115 PRINT C$;"|";LEN(D$);POS(A$,A$[2,3])
125 A$=D$[0.5+1,3*1]
135 C$[1,POS(B$,"A")]=" ."
145 C$[LEN(A$),LEN(A$)]="2+.C+"
155 IF B$[0.5+1,2]#B$[0.5+1,0.5+1] THEN 160
160 PRINT "T160"
170 PRINT D$[7],A$;C$
180 IF C$[3*1]<B$[LEN(B$),3*1] THEN 185
185 PRINT "T185"
195 D$="8032--2. 0"
205 PRINT "[";D$;"]",VAL(D$)
215 D$=A$
225 PRINT C$[2.5],B$[3*1];C$[1,3*1]
235 C$=A$
245 PRINT D$[3*1,1.5],D$;A$[LEN(A$)]
255 D$="-5.45"
265 PRINT "[";D$;"]",VAL(D$)
275 PRINT D$[LEN(A$)],A$;A$[LEN(A$)]
285 PRINT D$;"|";LEN(A$);POS(B$,B$[5,5])
295 B$[0.5+1]=D$[LEN(C$)+1]
305 PRINT C$;"|";LEN(B$);POS(B$,B$[5,5])
315 IF A$[LEN(B$),3*1]>C$[POS(B$,"A"),0.5+1] THEN 320
320 PRINT "T320"
330 PRINT D$;"|";LEN(A$);POS(B$,C$)
340 D$="8439E"
350 PRINT "[";D$;"]",VAL(D$)
360 D$="562"
370 PRINT "[";D$;"]",VAL(D$)
380 C$="--2B-  ."
390 A$[LEN(B$),2]=C$[2.5]
400 PRINT D$;"|";LEN(D$);POS(A$,C$)
410 PRINT C$[1];"|";LEN(A$);POS(A$,A$[2,3])
420 D$[2.5,2]="A"
430 PRINT D$[8,LEN(A$)];"|";LEN(D$);POS(A$,A$[2,3])
440 PRINT B$[2.5];"|";LEN(D$);POS(B$,C$)
450 IF D$[2.5]>=B$[2] THEN 455
455 PRINT "T455"
465 PRINT D$[2,2.5];"|";LEN(C$);POS(B$,A$[2,3])
475 PRINT A$[POS(B$,"A")];"|";LEN(A$);POS(A$,D$)
485 PRINT A$[LEN(B$)];"|";LEN(A$);POS(B$,D$)
495 PRINT D$,D$[POS(B$,"A")];D$[1]
505 PRINT A$[3,1];"|";LEN(B$);POS(A$,C$)
515 D$=".42860"
525 PRINT "[";D$;"]",VAL(D$)
535 PRINT A$[1,14];"|";LEN(D$);POS(B$,A$[2,3])
545 PRINT B$[1.5];"|";LEN(B$);POS(A$,B$[5,5])
555 PRINT C$[1],B$[1,LEN(A$)];C$
565 PRINT D$[LEN(B$)];"|";LEN(B$);POS(B$,C$)
575 C$[LEN(A$),2.5]=B$[LEN(A$),1]
585 B$[1.5,LEN(B$)]="2"
595 PRINT C$[LEN(C$)+1];"|";LEN(A$);POS(A$,A$[2,3])
605 D$=C$[1.5]
615 PRINT A$[1.5,2.5];"|";LEN(C$);POS(B$,B$[5,5])
625 PRINT B$[LEN(B$),2.5],C$[POS(B$,"A"),LEN(B$)];A$[3*1,4]
635 PRINT A$,C$;D$[LEN(A$)]
645 PRINT D$[LEN(A$)];"|";LEN(D$);POS(A$,C$)
655 D$="3657"
665 PRINT "[";D$;"]",VAL(D$)
675 B$[LEN(A$)]=C$
685 D$="78"
695 PRINT "[";D$;"]",VAL(D$)
705 D$="5"
715 PRINT "[";D$;"]",VAL(D$)
725 PRINT B$,B$[POS(B$,"A"),POS(B$,"A")];C$[2]
735 PRINT C$[2.5];"|";LEN(C$);POS(B$,C$)
745 B$[LEN(B$)]=""
755 B$[2]=B$
765 END
