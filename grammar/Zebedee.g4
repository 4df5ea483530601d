// The Zebedee language (docs/language.md sections 2-5), as implemented by zebc.
//
// The grammar is deliberately permissive: it accepts everything that has the
// *shape* of Zebedee and leaves the rest to later stages. In particular
//  - any expression is accepted wherever one is expected (types are checked
//    by semantic analysis: `Place UP at @PA(s)` parses);
//  - key postures and transitions may come in any order (alternation is a
//    semantic rule), and DEP/alias declarations may be interleaved;
//  - every statement form is accepted in every body; the AST builder
//    (frontend/parse/ast_builder.cpp) reports `Accel` outside a transition,
//    `Place` inside one, section labels outside a key posture, and vectors
//    without three components, with precise messages;
//  - malformed tokens (bad numbers, unterminated strings, unclosed comments,
//    stray characters) are lexed as error tokens so the lexer never fails;
//    the parser front end reports them and hands the parser a clean stream.
grammar Zebedee;

// ---------------------------------------------------------------- parser

file      : item* EOF ;
item      : useDecl | sequence | macro ;

useDecl   : USE STRING ;
sequence  : SEQUENCE STRING seqItem* END STRING? ;
seqItem   : depDecl | alias | keyPosture | transition ;
macro     : MACRO IDENT LPAREN params? RPAREN stmt* END ;
params    : VAR (COMMA VAR)* ;

depDecl   : DEP IDENT EQ expr ;
alias     : IDENT ASSIGN expr ;

keyPosture : KEY_POSTURE LPAREN expr RPAREN LBRACE stmt* RBRACE ;
transition : TRANSITION LPAREN expr RPAREN LBRACE stmt* RBRACE ;

stmt
  : sectionLabel                                  # labelStmt
  | PLACE expr AT expr                            # placeStmt
  | ORIENT expr rel=(ALONG | PERP) expr           # orientStmt
  | MACRO_CALL LPAREN args? RPAREN                # callStmt
  | FOR VAR EQ expr (COMMA expr)* stmt* END       # forStmt
  | alias                                         # aliasStmt
  | ACCEL expr                                    # accelStmt
  | ARC expr COLON expr                           # arcStmt
  ;
sectionLabel : (KEEP | HERE) COLON ;

args : expr (COMMA expr)* ;

expr
  : MINUS expr                                    # negExpr
  | expr STAR expr                                # mulExpr
  | expr op=(PLUS | MINUS) expr                   # addExpr
  | primary                                       # primaryExpr
  ;

primary
  : NUMBER                                        # numberExpr
  | IDENT                                         # identExpr
  | SITE (LPAREN args? RPAREN)?                   # siteExpr
  | kind=(DIR_BANG | NRM_BANG | BANG) IDENT (LPAREN args? RPAREN)?  # boneVectorExpr
  | LT expr (PIPE expr | (COMMA expr)*) GT        # vectorExpr
  | LBRACK IDENT RBRACK                           # depRefExpr
  | VAR                                           # varRefExpr
  | LPAREN expr RPAREN                            # parenExpr
  ;

// ---------------------------------------------------------------- lexer

// Keywords are case-insensitive.
USE         : U S E ;
SEQUENCE    : S E Q U E N C E ;
END         : E N D ;
DEP         : D E P ;
MACRO       : M A C R O ;
KEY_POSTURE : K E Y '_' P O S T U R E ;
TRANSITION  : T R A N S I T I O N ;
KEEP        : K E E P ;
HERE        : H E R E ;
FOR         : F O R ;
PLACE       : P L A C E ;
AT          : A T ;
ORIENT      : O R I E N T ;
ALONG       : A L O N G ;
ACCEL       : A C C E L ;
ARC         : A R C ;

// `DIR!` and `NRM!` are single tokens: the longest match beats IDENT.
DIR_BANG    : D I R '!' ;
NRM_BANG    : N R M '!' ;

SITE        : '@' NAME ;
MACRO_CALL  : '#' NAME ;
VAR         : '$' NAME ;
IDENT       : NAME ;

NUMBER      : DIGITS ('.' DIGITS)? ;
// `1.2.3`, `1.`, `.5`, `12abc`: one error token rather than a cascade.
BAD_NUMBER  : DIGITS ('.' DIGITS?)+
            | '.' DIGITS ('.' DIGITS?)*
            | DIGITS ('.' DIGITS)? [a-zA-Z_] [a-zA-Z0-9_]*
            ;

STRING      : '"' STRING_CHAR* '"' ;
// A string still open at the end of its line; a terminated string is longer.
UNTERMINATED_STRING : '"' STRING_CHAR* ;
fragment STRING_CHAR : ~["\\\r\n] | '\\' ~[\r\n] ;

PERP        : '_|_' ;
ASSIGN      : ':=' ;
COLON       : ':' ;
EQ          : '=' ;
COMMA       : ',' ;
LPAREN      : '(' ;
RPAREN      : ')' ;
LBRACE      : '{' ;
RBRACE      : '}' ;
LBRACK      : '[' ;
RBRACK      : ']' ;
LT          : '<' ;
GT          : '>' ;
PIPE        : '|' ;
PLUS        : '+' ;
MINUS       : '-' ;
STAR        : '*' ;
BANG        : '!' ;

LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
// A block comment still open at the end of the file (a closed one is longer).
UNCLOSED_COMMENT : '/*' ( ~'*' | '*'+ ~[*/] )* '*'* ;
WS          : [ \t\r\n\f]+ -> skip ;
// Anything else: reported as an unexpected character, never a lexer error.
BAD_CHAR    : . ;

fragment NAME   : [a-zA-Z_] [a-zA-Z0-9_]* ;
fragment DIGITS : [0-9]+ ;
fragment A : [aA] ; fragment B : [bB] ; fragment C : [cC] ; fragment D : [dD] ;
fragment E : [eE] ; fragment F : [fF] ; fragment G : [gG] ; fragment H : [hH] ;
fragment I : [iI] ; fragment J : [jJ] ; fragment K : [kK] ; fragment L : [lL] ;
fragment M : [mM] ; fragment N : [nN] ; fragment O : [oO] ; fragment P : [pP] ;
fragment Q : [qQ] ; fragment R : [rR] ; fragment S : [sS] ; fragment T : [tT] ;
fragment U : [uU] ; fragment V : [vV] ; fragment W : [wW] ; fragment X : [xX] ;
fragment Y : [yY] ; fragment Z : [zZ] ;
