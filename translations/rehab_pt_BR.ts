<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>rehab::control</name>
    <message>
        <source>%1: bits must be between 1 and 32 (got %2).</source>
        <translation>%1: os bits devem estar entre 1 e 32 (recebido %2).</translation>
    </message>
    <message>
        <source>%1: the range must be finite with its upper end above its lower end (got %2 .. %3 V).</source>
        <translation>%1: a faixa deve ser finita, com o limite superior acima do inferior (recebido %2 .. %3 V).</translation>
    </message>
    <message>
        <source>Sampling time Ts must be a positive number of seconds (got %1).</source>
        <translation>O tempo de amostragem Ts deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>The real sampling period must be positive, or 0 for Ts (got %1).</source>
        <translation>O período de amostragem real deve ser positivo, ou 0 para usar Ts (recebido %1).</translation>
    </message>
    <message>
        <source>Duration must be a positive number of seconds (got %1).</source>
        <translation>A duração deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>Duration %1 s at a sampling period of %2 s needs more than 50 million samples; shorten the duration or lengthen Ts.</source>
        <translation>A duração de %1 s com período de amostragem de %2 s exige mais de 50 milhões de amostras; reduza a duração ou aumente Ts.</translation>
    </message>
    <message>
        <source>The setpoint must be a finite number (got %1).</source>
        <translation>A referência deve ser um número finito (recebido %1).</translation>
    </message>
    <message>
        <source>The gains Kp, Ki and Kd must be finite numbers.</source>
        <translation>Os ganhos Kp, Ki e Kd devem ser números finitos.</translation>
    </message>
    <message>
        <source>The actuator limits must have the maximum above the minimum.</source>
        <translation>Os limites do atuador devem ter o máximo acima do mínimo.</translation>
    </message>
    <message>
        <source>The output limit must have its maximum above its minimum.</source>
        <translation>O limite de saída deve ter o máximo acima do mínimo.</translation>
    </message>
    <message>
        <source>The anti-windup tracking time must be 0 (automatic) or a positive number of seconds.</source>
        <translation>O tempo de rastreamento do anti-windup deve ser 0 (automático) ou um número positivo de segundos.</translation>
    </message>
    <message>
        <source>A setpoint or plant-gain profile holds a value that is not a finite number.</source>
        <translation>Um perfil de referência ou de ganho da planta contém um valor que não é um número finito.</translation>
    </message>
    <message>
        <source>The characteristic polynomial is zero for every gain: check the numerator and denominator.</source>
        <translation>O polinômio característico é zero para qualquer ganho: verifique o numerador e o denominador.</translation>
    </message>
    <message>
        <source>The plant's denominator is zero: give its coefficients in descending powers of s.</source>
        <translation>O denominador da planta é zero: informe seus coeficientes em potências decrescentes de s.</translation>
    </message>
    <message>
        <source>The plant's numerator is zero: there is no loop to analyse.</source>
        <translation>O numerador da planta é zero: não há malha a analisar.</translation>
    </message>
    <message>
        <source>The plant is improper (numerator degree %1 above denominator degree %2): it cannot be realized.</source>
        <translation>A planta é imprópria (grau do numerador %1 acima do grau do denominador %2): ela não pode ser realizada.</translation>
    </message>
    <message>
        <source>The sampling time must be positive (or 0 for the continuous loop).</source>
        <translation>O tempo de amostragem deve ser positivo (ou 0 para a malha contínua).</translation>
    </message>
    <message>
        <source>The plant could not be discretized at Ts = %1 s.</source>
        <translation>Não foi possível discretizar a planta com Ts = %1 s.</translation>
    </message>
    <message>
        <source>The plant was prepared for another sampling time.</source>
        <translation>A planta foi preparada para outro tempo de amostragem.</translation>
    </message>
    <message>
        <source>Ki and Kd must be finite numbers.</source>
        <translation>Ki e Kd devem ser números finitos.</translation>
    </message>
    <message>
        <source>At Ts = %1 s this loop's characteristic polynomial is too ill-conditioned (all its roots crowd near z = 1): the exact Kp set and the roots disagree at Kp = %2. Use a longer Ts or a lower-order plant model.</source>
        <translation>Com Ts = %1 s o polinômio característico desta malha é mal condicionado demais (todas as raízes se acumulam perto de z = 1): o conjunto exato de Kp e as raízes discordam em Kp = %2. Use um Ts maior ou um modelo de planta de ordem menor.</translation>
    </message>
    <message>
        <source>The plant gain must be a non-zero number.</source>
        <translation>O ganho da planta deve ser um número diferente de zero.</translation>
    </message>
    <message>
        <source>The plant time constant must be positive.</source>
        <translation>A constante de tempo da planta deve ser positiva.</translation>
    </message>
    <message>
        <source>Pole placement needs a PI or PID controller (a P controller leaves a steady-state error).</source>
        <translation>A alocação de polos precisa de um controlador PI ou PID (um controlador P deixa erro de regime).</translation>
    </message>
    <message>
        <source>The damping must be positive (0.7 to 1 is usual).</source>
        <translation>O amortecimento deve ser positivo (0,7 a 1 é o usual).</translation>
    </message>
    <message>
        <source>Give a positive settling time or target bandwidth.</source>
        <translation>Informe um tempo de estabelecimento ou uma banda passante alvo positivos.</translation>
    </message>
    <message>
        <source>The sampling time of the digital loop must be positive.</source>
        <translation>O tempo de amostragem da malha digital deve ser positivo.</translation>
    </message>
    <message>
        <source>Kd = %1 makes 1 + K Kd / T non-positive: the loop cannot be placed; use a smaller |Kd|.</source>
        <translation>Kd = %1 torna 1 + K Kd / T não positivo: os polos da malha não podem ser alocados; use um |Kd| menor.</translation>
    </message>
    <message>
        <source>Kp came out negative (%1): the target is slower than the motor itself.</source>
        <translation>Kp saiu negativo (%1): o alvo é mais lento que o próprio motor.</translation>
    </message>
    <message>
        <source>wn Ts = %1 is large: the digital loop at Ts = %2 s will differ from the continuous design.</source>
        <translation>wn Ts = %1 é grande: a malha digital com Ts = %2 s será diferente do projeto contínuo.</translation>
    </message>
    <message>
        <source>The designed gains are not stable in the digital loop at Ts = %1 s: choose a slower target.</source>
        <translation>Os ganhos projetados não são estáveis na malha digital com Ts = %1 s: escolha um alvo mais lento.</translation>
    </message>
</context>
<context>
    <name>rehab::device</name>
    <message>
        <source>%1 = %2 is negative: the firmware reads exactly 11 characters and a negative value with 4 decimals needs 12. Nothing was sent; change the design so that %1 is not negative.</source>
        <translation>%1 = %2 é negativo: o firmware lê exatamente 11 caracteres e um valor negativo com 4 casas decimais precisa de 12. Nada foi enviado; altere o projeto para que %1 não seja negativo.</translation>
    </message>
    <message>
        <source>%1 = %2 cannot be written in the firmware's 11-character format. Nothing was sent.</source>
        <translation>%1 = %2 não pode ser escrito no formato de 11 caracteres do firmware. Nada foi enviado.</translation>
    </message>
    <message>
        <source>TS must be above 0 s. Nothing was sent.</source>
        <translation>TS deve ser maior que 0 s. Nada foi enviado.</translation>
    </message>
    <message>
        <source>N = %1 increments does not fit Timer 0 (1 .. 65535). Nothing was sent; choose another sampling time or clock.</source>
        <translation>N = %1 incrementos não cabe no Timer 0 (1 .. 65535). Nada foi enviado; escolha outro tempo de amostragem ou outro clock.</translation>
    </message>
    <message>
        <source>%1 must be exactly %2 characters (got "%3", %4). Nothing was sent.</source>
        <translation>%1 deve ter exatamente %2 caracteres (recebido "%3", %4). Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = "%2" contains a character the firmware cannot read. Nothing was sent.</source>
        <translation>%1 = "%2" contém um caractere que o firmware não consegue ler. Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = "%2" is not a number the firmware can read. Nothing was sent.</source>
        <translation>%1 = "%2" não é um número que o firmware consiga ler. Nada foi enviado.</translation>
    </message>
    <message>
        <source>T0CON code "%1" is not one of 00 .. 08. Nothing was sent.</source>
        <translation>O código T0CON "%1" não está entre 00 .. 08. Nada foi enviado.</translation>
    </message>
    <message>
        <source>N must be at least 1 increment. Nothing was sent.</source>
        <translation>N deve ser de pelo menos 1 incremento. Nada foi enviado.</translation>
    </message>
    <message>
        <source>The board started its boot readout instead of the configuration prompt: SW1 is in normal mode. Set SW1 (RE0) to config (0) and reset the board.</source>
        <translation>A placa começou a leitura de inicialização em vez do pedido de configuração: a SW1 está no modo normal. Coloque a SW1 (RE0) em configuração (0) e reinicie a placa.</translation>
    </message>
    <message>
        <source>The readout ended after %1 of 7 parameters; the board's firmware may differ from the thesis's appendix F.</source>
        <translation>A leitura terminou após %1 de 7 parâmetros; o firmware da placa pode ser diferente do apêndice F da dissertação.</translation>
    </message>
    <message>
        <source>Header %1 of the readout is damaged: "%2".</source>
        <translation>O cabeçalho %1 da leitura está danificado: "%2".</translation>
    </message>
    <message>
        <source>Parameter %1 of the readout is "%2" where the firmware prints %3 there; the readout is damaged or began in the middle. Reset the board and read again.</source>
        <translation>O parâmetro %1 da leitura é "%2", onde o firmware imprime %3; a leitura está danificada ou começou no meio. Reinicie a placa e leia de novo.</translation>
    </message>
    <message>
        <source>The value line of %1 has no "=": "%2".</source>
        <translation>A linha de valor de %1 não tem "=": "%2".</translation>
    </message>
    <message>
        <source>The readout has more than 7 parameters; the board's firmware may differ from the thesis's appendix F.</source>
        <translation>A leitura tem mais de 7 parâmetros; o firmware da placa pode ser diferente do apêndice F da dissertação.</translation>
    </message>
    <message>
        <source>%1 (sent %2, the board holds %3)</source>
        <translation>%1 (enviado %2, a placa contém %3)</translation>
    </message>
    <message>
        <source>%1 (sent %2, not stored: the firmware uses its default %3)</source>
        <translation>%1 (enviado %2, não gravado: o firmware usa seu padrão %3)</translation>
    </message>
    <message>
        <source>Verified: the board's readout shows exactly the configuration sent (%1).</source>
        <translation>Verificado: a leitura da placa mostra exatamente a configuração enviada (%1).</translation>
    </message>
    <message>
        <source>NOT verified: the board does not hold what was sent: %1. The board now holds a partial or different configuration, which the firmware completes with its built-in defaults. Do not use it on a patient: set SW1 to config, reset the board and push again.</source>
        <translation>NÃO verificado: a placa não contém o que foi enviado: %1. A placa agora tem uma configuração parcial ou diferente, que o firmware completa com seus valores padrão. Não a use em um paciente: coloque a SW1 em configuração, reinicie a placa e envie novamente.</translation>
    </message>
    <message>
        <source>fault "%1" is not drop:N, corrupt:N, stop:N or disconnect:N with N the configuration character (0 .. 61)</source>
        <translation>a falha "%1" não é drop:N, corrupt:N, stop:N ou disconnect:N, com N o caractere da configuração (0 .. 61)</translation>
    </message>
    <message>
        <source>"%1" is not a fault; use drop:N, corrupt:N, stop:N or disconnect:N (N counts received frames from 0)</source>
        <translation>"%1" não é uma falha; use drop:N, corrupt:N, stop:N ou disconnect:N (N conta os quadros recebidos a partir de 0)</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: write "time_s flow" or "time_s command" (e.g. "1.5 0.4" or "2 forward").</source>
        <translation>Linha %1 do roteiro de fluxo: escreva "tempo_s fluxo" ou "tempo_s comando" (por exemplo "1.5 0.4" ou "2 forward").</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: the times must not decrease.</source>
        <translation>Linha %1 do roteiro de fluxo: os tempos não podem diminuir.</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: "%2" is neither a number nor a command (stop, forward, backward, left, right).</source>
        <translation>Linha %1 do roteiro de fluxo: "%2" não é um número nem um comando (stop, forward, backward, left, right).</translation>
    </message>
    <message>
        <source>Cannot read the flow script %1: %2.</source>
        <translation>Não foi possível ler o roteiro de fluxo %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::AuditLog</name>
    <message>
        <source>Cannot create the folder of the audit log %1.</source>
        <translation>Não foi possível criar a pasta do registro de auditoria %1.</translation>
    </message>
    <message>
        <source>Cannot write the audit log %1: %2.</source>
        <translation>Não foi possível gravar o registro de auditoria %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::DspSession</name>
    <message>
        <source>No identity from the chair on %1: %2</source>
        <translation>Nenhuma identificação da cadeira em %1: %2</translation>
    </message>
    <message>
        <source>The chair's IDENTITY answer is malformed (%1 bytes); is this a wheelchair DSP?</source>
        <translation>A resposta IDENTITY da cadeira está malformada (%1 bytes); isto é um DSP de cadeira de rodas?</translation>
    </message>
    <message>
        <source>The chair speaks protocol %1.%2; this workbench speaks %3.%4. Update the firmware or the workbench.</source>
        <translation>A cadeira fala o protocolo %1.%2; esta bancada fala %3.%4. Atualize o firmware ou a bancada.</translation>
    </message>
    <message>
        <source>The chair has %1 parameters; this workbench knows %2. Update the firmware or the workbench.</source>
        <translation>A cadeira tem %1 parâmetros; esta bancada conhece %2. Atualize o firmware ou a bancada.</translation>
    </message>
    <message>
        <source>the port is not open</source>
        <translation>a porta não está aberta</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>sem resposta</translation>
    </message>
    <message>
        <source>writing to the port failed: %1</source>
        <translation>a escrita na porta falhou: %1</translation>
    </message>
    <message>
        <source>the link failed: %1</source>
        <translation>o enlace falhou: %1</translation>
    </message>
    <message>
        <source>the port closed</source>
        <translation>a porta foi fechada</translation>
    </message>
    <message>
        <source>the chair reported a damaged frame (%1)</source>
        <translation>a cadeira relatou um quadro danificado (%1)</translation>
    </message>
    <message>
        <source>the chair refused the request: %1</source>
        <translation>a cadeira recusou o pedido: %1</translation>
    </message>
    <message>
        <source>no answer within %1 ms</source>
        <translation>sem resposta em %1 ms</translation>
    </message>
    <message>
        <source>%1 after %2 tries; check the cable and that the chair is powered, then try again.</source>
        <translation>%1 após %2 tentativas; verifique o cabo e se a cadeira está ligada, e tente de novo.</translation>
    </message>
    <message>
        <source>the chair's answer for parameter %1 is malformed</source>
        <translation>a resposta da cadeira para o parâmetro %1 está malformada</translation>
    </message>
    <message>
        <source>there is no parameter %1</source>
        <translation>não existe o parâmetro %1</translation>
    </message>
    <message>
        <source>Reading %1: %2</source>
        <translation>Lendo %1: %2</translation>
    </message>
    <message>
        <source>the COMMITTED answer is malformed</source>
        <translation>a resposta COMMITTED está malformada</translation>
    </message>
    <message>
        <source>the HASH answer is malformed</source>
        <translation>a resposta HASH está malformada</translation>
    </message>
    <message>
        <source>The configuration has %1 values; the chair has %2 parameters.</source>
        <translation>A configuração tem %1 valores; a cadeira tem %2 parâmetros.</translation>
    </message>
    <message>
        <source>Writing %1 failed: %2 Nothing was committed: the chair's flash still holds its previous set.</source>
        <translation>A escrita de %1 falhou: %2 Nada foi gravado: a flash da cadeira ainda guarda o conjunto anterior.</translation>
    </message>
    <message>
        <source>%1: sent %2, the chair holds %3 (%4)</source>
        <translation>%1: enviado %2, a cadeira guarda %3 (%4)</translation>
    </message>
    <message>
        <source>The chair did not take every value, so nothing was committed: %1. Fix the configuration and push again.</source>
        <translation>A cadeira não aceitou todos os valores, então nada foi gravado: %1. Corrija a configuração e envie de novo.</translation>
    </message>
    <message>
        <source>Commit failed: %1 The values are in the chair's RAM only and are lost at power-off.</source>
        <translation>A gravação falhou: %1 Os valores estão só na RAM da cadeira e se perdem ao desligar.</translation>
    </message>
    <message>
        <source>Committed, but the re-read failed: %1 Read the chair again to verify.</source>
        <translation>Gravado, mas a releitura falhou: %1 Leia a cadeira de novo para verificar.</translation>
    </message>
    <message>
        <source>Committed, but the chair's set does not match what was sent: expected hash %1, flash %2, RAM %3. Push again.</source>
        <translation>Gravado, mas o conjunto da cadeira não confere com o enviado: hash esperado %1, flash %2, RAM %3. Envie de novo.</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18PushEngine</name>
    <message>
        <source>The board sent more than %1 bytes without the expected answer; it is not running the configuration dialogue of the thesis's firmware.</source>
        <translation>A placa enviou mais de %1 bytes sem a resposta esperada; ela não está executando o diálogo de configuração do firmware da dissertação.</translation>
    </message>
    <message>
        <source>The board cancelled the configuration (it did not receive a `C`). Reset the board with SW1 at config and push again.</source>
        <translation>A placa cancelou a configuração (não recebeu um `C`). Reinicie a placa com a SW1 em configuração e envie novamente.</translation>
    </message>
    <message>
        <source>Echo mismatch at %1 character %2 of %3: sent '%4', the board echoed '%5' (what it stored in EEPROM).</source>
        <translation>Eco diferente em %1, caractere %2 de %3: enviado '%4', a placa ecoou '%5' (o que ela gravou na EEPROM).</translation>
    </message>
    <message>
        <source>All 62 characters were echoed, but the board's readout cannot be read: %1</source>
        <translation>Os 62 caracteres foram ecoados, mas a leitura da placa não pode ser interpretada: %1</translation>
    </message>
    <message>
        <source>The board holds the configuration sent and runs it.</source>
        <translation>A placa contém a configuração enviada e a executa.</translation>
    </message>
    <message>
        <source>The board holds a partial or different configuration, completed with the firmware's defaults.</source>
        <translation>A placa contém uma configuração parcial ou diferente, completada com os valores padrão do firmware.</translation>
    </message>
    <message>
        <source>No configuration prompt from the board within %1 s. Check the cable and the port, set SW1 to config and reset the board.</source>
        <translation>Nenhum pedido de configuração da placa em %1 s. Verifique o cabo e a porta, coloque a SW1 em configuração e reinicie a placa.</translation>
    </message>
    <message>
        <source>The board echoed the `C` as a character: it was in the middle of an earlier configuration and stored it as part of a value.</source>
        <translation>A placa ecoou o `C` como um caractere: ela estava no meio de uma configuração anterior e o gravou como parte de um valor.</translation>
    </message>
    <message>
        <source>No configuration prompt from the board within %1 s, and no answer to `C`. Check the cable and the port, set SW1 to config and reset the board.</source>
        <translation>Nenhum pedido de configuração da placa em %1 s, e nenhuma resposta ao `C`. Verifique o cabo e a porta, coloque a SW1 em configuração e reinicie a placa.</translation>
    </message>
    <message>
        <source>The board did not answer the `C` within %1 s.</source>
        <translation>A placa não respondeu ao `C` em %1 s.</translation>
    </message>
    <message>
        <source>The board did not ask for %1 within %2 s: it stopped answering.</source>
        <translation>A placa não pediu %1 em %2 s: ela parou de responder.</translation>
    </message>
    <message>
        <source>No echo for %1 character %2 of %3 within %4 ms: the character or its echo was lost, or the board stopped answering.</source>
        <translation>Sem eco para %1, caractere %2 de %3, em %4 ms: o caractere ou seu eco se perdeu, ou a placa parou de responder.</translation>
    </message>
    <message>
        <source>All 62 characters were echoed, but the board's readout stopped or did not come (silent for %1 s).</source>
        <translation>Os 62 caracteres foram ecoados, mas a leitura da placa parou ou não veio (silêncio por %1 s).</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>The connection to the board was lost: %1.</source>
        <translation>A conexão com a placa foi perdida: %1.</translation>
    </message>
    <message>
        <source>Set SW1 to config, reset the board and push again before using it.</source>
        <translation>Coloque a SW1 em configuração, reinicie a placa e envie novamente antes de usá-la.</translation>
    </message>
    <message>
        <source>Nothing was sent: the board keeps the configuration it had.</source>
        <translation>Nada foi enviado: a placa mantém a configuração que tinha.</translation>
    </message>
    <message>
        <source>Only the `C` was sent. If the board received it, it has written the TS marker, waits for TS and otherwise keeps the configuration it had; if its EEPROM held no TS before, it now reads garbage for TS. %1</source>
        <translation>Somente o `C` foi enviado. Se a placa o recebeu, ela gravou o marcador de TS, espera o TS e, fora isso, mantém a configuração que tinha; se a EEPROM não tinha TS antes, agora ela lê lixo para TS. %1</translation>
    </message>
    <message>
        <source>All 62 characters were stored and echoed, but the readout was not checked: reset the board with SW1 at normal and read its configuration (rehabctl device read) to verify it.</source>
        <translation>Os 62 caracteres foram gravados e ecoados, mas a leitura não foi conferida: reinicie a placa com a SW1 em normal e leia a configuração (rehabctl device read) para verificá-la.</translation>
    </message>
    <message>
        <source>%1 is partly written (%2 of %3 characters confirmed%4; the rest of it is what the EEPROM held before)</source>
        <translation>%1 está escrito em parte (%2 de %3 caracteres confirmados%4; o restante é o que a EEPROM tinha antes)</translation>
    </message>
    <message>
        <source>, one more sent without its echo: it may or may not be stored</source>
        <translation>, mais um enviado sem eco: ele pode ou não ter sido gravado</translation>
    </message>
    <message>
        <source>The board holds a PARTIAL configuration: %1 of 62 characters confirmed.</source>
        <translation>A placa contém uma configuração PARCIAL: %1 de 62 caracteres confirmados.</translation>
    </message>
    <message>
        <source>Stored as sent: %1.</source>
        <translation>Gravado como enviado: %1.</translation>
    </message>
    <message>
        <source>Not written: %1 (the board keeps what its EEPROM held there, or runs the firmware's defaults where nothing was stored).</source>
        <translation>Não escrito: %1 (a placa mantém o que a EEPROM tinha ali, ou usa os valores padrão do firmware onde nada foi gravado).</translation>
    </message>
    <message>
        <source>The board waits for the remaining characters; after a reset it runs this partial configuration completed with old values or defaults.</source>
        <translation>A placa espera os caracteres restantes; após reiniciar, ela executa esta configuração parcial completada com valores antigos ou padrão.</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18ReadEngine</name>
    <message>
        <source>The board sent more than %1 bytes without a boot readout.</source>
        <translation>A placa enviou mais de %1 bytes sem uma leitura de inicialização.</translation>
    </message>
    <message>
        <source>The board's boot readout stopped before its end.</source>
        <translation>A leitura de inicialização da placa parou antes do fim.</translation>
    </message>
    <message>
        <source>No boot readout from the board within %1 s. Reset the board (SW1 at normal) after starting the read.</source>
        <translation>Nenhuma leitura de inicialização da placa em %1 s. Reinicie a placa (SW1 em normal) depois de iniciar a leitura.</translation>
    </message>
    <message>
        <source>The connection to the board was lost: %1.</source>
        <translation>A conexão com a placa foi perdida: %1.</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18Session</name>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18VirtualDevice</name>
    <message>
        <source>Give the path where the virtual board's link is created.</source>
        <translation>Informe o caminho onde o link da placa virtual será criado.</translation>
    </message>
    <message>
        <source>The time scale must be above 0 and at most 100 (1 is real time).</source>
        <translation>A escala de tempo deve ser maior que 0 e no máximo 100 (1 é tempo real).</translation>
    </message>
    <message>
        <source>Cannot use %1 as the EEPROM file: %2.</source>
        <translation>Não foi possível usar %1 como arquivo da EEPROM: %2.</translation>
    </message>
    <message>
        <source>Cannot open the EEPROM file %1.</source>
        <translation>Não foi possível abrir o arquivo da EEPROM %1.</translation>
    </message>
    <message>
        <source>Cannot create a pseudo-terminal: %1.</source>
        <translation>Não foi possível criar um pseudoterminal: %1.</translation>
    </message>
    <message>
        <source>%1 exists and is not a link; choose another path for the virtual board.</source>
        <translation>%1 existe e não é um link; escolha outro caminho para a placa virtual.</translation>
    </message>
    <message>
        <source>Cannot create the link %1: %2.</source>
        <translation>Não foi possível criar o link %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::SerialLink</name>
    <message>
        <source>Cannot open %1: %2. Check the port name and that no other program uses it.</source>
        <translation>Não foi possível abrir %1: %2. Verifique o nome da porta e se nenhum outro programa a está usando.</translation>
    </message>
    <message>
        <source>Cannot configure %1 for %2 baud 8N1: %3.</source>
        <translation>Não foi possível configurar %1 para %2 baud 8N1: %3.</translation>
    </message>
    <message>
        <source>The port is not open.</source>
        <translation>A porta não está aberta.</translation>
    </message>
    <message>
        <source>Writing to %1 failed: %2.</source>
        <translation>Falha ao escrever em %1: %2.</translation>
    </message>
    <message>
        <source>%1 disappeared (unplugged, or the board's link was closed)</source>
        <translation>%1 desapareceu (desconectado, ou o link da placa foi fechado)</translation>
    </message>
    <message>
        <source>%1 stopped working (%2); if the adapter was unplugged, plug it in again</source>
        <translation>%1 parou de funcionar (%2); se o adaptador foi desconectado, conecte-o novamente</translation>
    </message>
</context>
<context>
    <name>rehab::device::WheelchairVirtualDevice</name>
    <message>
        <source>no flash file yet</source>
        <translation>ainda não há arquivo de flash</translation>
    </message>
    <message>
        <source>the flash file is not a format-%1 image of %2 parameters</source>
        <translation>o arquivo de flash não é uma imagem no formato %1 de %2 parâmetros</translation>
    </message>
    <message>
        <source>the flash file's CRC-32 does not match</source>
        <translation>o CRC-32 do arquivo de flash não confere</translation>
    </message>
    <message>
        <source>the flash file's entry %1 is not parameter %2</source>
        <translation>a entrada %1 do arquivo de flash não é o parâmetro %2</translation>
    </message>
    <message>
        <source>Cannot write the flash file %1: %2.</source>
        <translation>Não foi possível gravar o arquivo de flash %1: %2.</translation>
    </message>
    <message>
        <source>Give the path where the virtual chair's link is created.</source>
        <translation>Informe o caminho onde o enlace da cadeira virtual é criado.</translation>
    </message>
    <message>
        <source>Cannot create a pseudo-terminal: %1.</source>
        <translation>Não foi possível criar um pseudoterminal: %1.</translation>
    </message>
    <message>
        <source>%1 exists and is not a link; choose another path for the virtual chair.</source>
        <translation>%1 existe e não é um enlace; escolha outro caminho para a cadeira virtual.</translation>
    </message>
    <message>
        <source>Cannot create the link %1: %2.</source>
        <translation>Não foi possível criar o link %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::dsp</name>
    <message>
        <source>the frame's CRC did not match (the line corrupted it)</source>
        <translation>o CRC do quadro não conferiu (a linha o corrompeu)</translation>
    </message>
    <message>
        <source>the frame's length byte is above the largest payload</source>
        <translation>o byte de comprimento do quadro excede a maior carga útil</translation>
    </message>
    <message>
        <source>the device does not know the message type</source>
        <translation>o dispositivo não conhece o tipo de mensagem</translation>
    </message>
    <message>
        <source>the payload's size does not fit the message type</source>
        <translation>o tamanho da carga útil não corresponde ao tipo de mensagem</translation>
    </message>
    <message>
        <source>the device has no parameter with that id</source>
        <translation>o dispositivo não tem parâmetro com esse id</translation>
    </message>
    <message>
        <source>writing the flash failed; the previous set is still in flash</source>
        <translation>a gravação da flash falhou; o conjunto anterior continua na flash</translation>
    </message>
    <message>
        <source>the device speaks another major protocol version</source>
        <translation>o dispositivo fala outra versão principal do protocolo</translation>
    </message>
    <message>
        <source>unknown error code %1</source>
        <translation>código de erro desconhecido %1</translation>
    </message>
    <message>
        <source>stored as sent</source>
        <translation>guardado como enviado</translation>
    </message>
    <message>
        <source>outside the range: the device holds the nearest limit</source>
        <translation>fora da faixa: o dispositivo guarda o limite mais próximo</translation>
    </message>
    <message>
        <source>refused: not a finite number</source>
        <translation>recusado: não é um número finito</translation>
    </message>
    <message>
        <source>refused: inconsistent with the other sip-and-puff parameters</source>
        <translation>recusado: inconsistente com os outros parâmetros de sopro e sucção</translation>
    </message>
    <message>
        <source>rounded to an integer</source>
        <translation>arredondado para um inteiro</translation>
    </message>
    <message>
        <source>unknown status %1</source>
        <translation>estado desconhecido %1</translation>
    </message>
</context>
<context>
    <name>rehab::eenm</name>
    <message>
        <source>DANGER: the controller asked for %1 V, outside the D/A range, and the firmware's code wrapped around (first at t = %2 s, %3 samples in all): the stimulator output jumps to the opposite end. Widen the D/A range, lower the gains, use the derivative on the measurement, or ask for a longer settling time.</source>
        <translation>PERIGO: o controlador pediu %1 V, fora da faixa do D/A, e o código do firmware deu a volta (primeiro em t = %2 s, %3 amostras ao todo): a saída do estimulador salta para o extremo oposto. Amplie a faixa do D/A, reduza os ganhos, use a derivada sobre a medição ou peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>The controller output went beyond the D/A range for %1 samples and was held at its limit; the response is slower than designed.</source>
        <translation>A saída do controlador passou da faixa do D/A durante %1 amostras e foi mantida no limite; a resposta fica mais lenta que o projetado.</translation>
    </message>
    <message>
        <source>The stimulator output was at its limit for %1 samples.</source>
        <translation>A saída do estimulador ficou no limite durante %1 amostras.</translation>
    </message>
    <message>
        <source>The force signal left the A/D range for %1 samples; widen the A/D range.</source>
        <translation>O sinal de força saiu da faixa do A/D durante %1 amostras; amplie a faixa do A/D.</translation>
    </message>
    <message>
        <source>The simulated loop is unstable: its output grew without bound. Do not use these gains.</source>
        <translation>A malha simulada é instável: sua saída cresceu sem limite. Não use estes ganhos.</translation>
    </message>
    <message>
        <source>%1 = %2 needs %3 bits of mantissa, more than IEEE single precision has: the firmware will lose it to rounding.</source>
        <translation>%1 = %2 precisa de %3 bits de mantissa, mais do que a precisão simples IEEE tem: o firmware o perderá no arredondamento.</translation>
    </message>
    <message>
        <source>The A/D has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation>O A/D tem %1 bits; são necessários %2 para uma precisão de %3 % da referência.</translation>
    </message>
    <message>
        <source>The D/A has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation>O D/A tem %1 bits; são necessários %2 para uma precisão de %3 % da referência.</translation>
    </message>
    <message>
        <source>The loop could not be simulated for this plant.</source>
        <translation>Não foi possível simular a malha para esta planta.</translation>
    </message>
    <message>
        <source>The response has not settled within the %1 s simulated; simulate longer or check the design.</source>
        <translation>A resposta não se estabeleceu nos %1 s simulados; simule por mais tempo ou verifique o projeto.</translation>
    </message>
    <message>
        <source>Average patient (EENM-PID program)</source>
        <translation>Paciente médio (programa EENM-PID)</translation>
    </message>
    <message>
        <source>Patient 1 (Law &amp; Shields 2006)</source>
        <translation>Paciente 1 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 2 (Law &amp; Shields 2006)</source>
        <translation>Paciente 2 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 3 (Law &amp; Shields 2006)</source>
        <translation>Paciente 3 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 4 (Law &amp; Shields 2006)</source>
        <translation>Paciente 4 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>%1 must be a number above 0 and at most %2%3 (got %4).</source>
        <translation>%1 deve ser um número acima de 0 e no máximo %2%3 (recebido %4).</translation>
    </message>
    <message>
        <source>The clock must be above 0 and at most 1000 MHz (got %1).</source>
        <translation>A frequência deve estar acima de 0 e no máximo 1000 MHz (recebido %1).</translation>
    </message>
    <message>
        <source>Ts must be a positive number of seconds (got %1).</source>
        <translation>Ts deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>Ts = %1 s is too long for Timer 0 at %2 MHz: even the 1:256 prescaler reaches only %3 s. Use a shorter Ts or a slower clock.</source>
        <translation>Ts = %1 s é longo demais para o Timer 0 a %2 MHz: mesmo o prescaler 1:256 alcança apenas %3 s. Use um Ts menor ou uma frequência mais baixa.</translation>
    </message>
    <message>
        <source>Ts = %1 s is shorter than one Timer 0 increment at %2 MHz (%3 s).</source>
        <translation>Ts = %1 s é menor que um incremento do Timer 0 a %2 MHz (%3 s).</translation>
    </message>
    <message>
        <source>Timer 0 cannot make exactly Ts = %1 s at %2 MHz: it will sample every %3 s (%4 % off). The controller still computes with Ts = %1 s; choose a Ts that is a whole number of %5 s steps to remove the mismatch.</source>
        <translation>O Timer 0 não consegue gerar exatamente Ts = %1 s a %2 MHz: ele amostrará a cada %3 s (%4 % de diferença). O controlador continua calculando com Ts = %1 s; escolha um Ts que seja um número inteiro de passos de %5 s para eliminar a diferença.</translation>
    </message>
    <message>
        <source>The plant could not be discretized at Ts = %1 s.</source>
        <translation>Não foi possível discretizar a planta com Ts = %1 s.</translation>
    </message>
    <message>
        <source>The discretized plant has a zero at the target pole; change Ts or the settling time.</source>
        <translation>A planta discretizada tem um zero no polo desejado; mude Ts ou o tempo de estabelecimento.</translation>
    </message>
    <message>
        <source>Ts must be a sampling time above 0 and at most 10 s (got %1).</source>
        <translation>Ts deve ser um tempo de amostragem acima de 0 e no máximo 10 s (recebido %1).</translation>
    </message>
    <message>
        <source>The settling time must be above 0 and at most 10000 s (got %1).</source>
        <translation>O tempo de estabelecimento deve estar acima de 0 e no máximo 10000 s (recebido %1).</translation>
    </message>
    <message>
        <source>The settling time %1 s is shorter than %2 samples of Ts = %3 s; ask for at least %4 s or a shorter Ts.</source>
        <translation>O tempo de estabelecimento de %1 s é menor que %2 amostras de Ts = %3 s; peça pelo menos %4 s ou um Ts menor.</translation>
    </message>
    <message>
        <source>psi must be above 0 and at most 10 (got %1).</source>
        <translation>psi deve estar acima de 0 e no máximo 10 (recebido %1).</translation>
    </message>
    <message>
        <source>The overshoot must be at least 0 % and below 100 % (got %1).</source>
        <translation>O sobressinal deve ser de pelo menos 0 % e abaixo de 100 % (recebido %1).</translation>
    </message>
    <message>
        <source>alpha must be above 0 and at most 1000 (got %1).</source>
        <translation>alfa deve estar acima de 0 e no máximo 1000 (recebido %1).</translation>
    </message>
    <message>
        <source>The controller held the stimulus at the clinical output limit for %1 samples; the force rises more slowly than designed.</source>
        <translation>O controlador manteve o estímulo no limite clínico de saída por %1 amostras; a força sobe mais devagar que o projetado.</translation>
    </message>
    <message>
        <source>The recording's columns have different lengths.</source>
        <translation>As colunas do registro têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The recording has %1 samples; at least %2 are needed to fit the muscle model.</source>
        <translation>O registro tem %1 amostras; são necessárias pelo menos %2 para ajustar o modelo do músculo.</translation>
    </message>
    <message>
        <source>The time column must increase in equal steps (row %1 breaks it); resample the recording.</source>
        <translation>A coluna de tempo deve crescer em passos iguais (a linha %1 quebra isso); reamostre o registro.</translation>
    </message>
    <message>
        <source>The stimulus never changes: there is no step to identify the muscle from.</source>
        <translation>O estímulo nunca muda: não há degrau a partir do qual identificar o músculo.</translation>
    </message>
    <message>
        <source>The stimulus does not end away from where it started: record one step, held to the end.</source>
        <translation>O estímulo não termina longe de onde começou: registre um degrau, mantido até o fim.</translation>
    </message>
    <message>
        <source>The step comes too late in the recording: keep recording at least %1 samples after it.</source>
        <translation>O degrau vem tarde demais no registro: continue registrando pelo menos %1 amostras depois dele.</translation>
    </message>
    <message>
        <source>The force is constant: the muscle did not respond, check the sensor and the electrodes.</source>
        <translation>A força é constante: o músculo não respondeu; verifique o sensor e os eletrodos.</translation>
    </message>
    <message>
        <source>The fit left the model's valid range (%1): the recording does not look like a muscle's step response.</source>
        <translation>O ajuste saiu da faixa válida do modelo (%1): o registro não parece a resposta ao degrau de um músculo.</translation>
    </message>
    <message>
        <source>A gain came out negative (Kp %1, Ki %2, Kd %3): this patient's muscle responds faster than the settling time asked for, and pole placement cannot slow it down with positive gains. Ask for a shorter settling time or use the z-plane method.</source>
        <translation>Um ganho saiu negativo (Kp %1, Ki %2, Kd %3): o músculo deste paciente responde mais rápido que o tempo de estabelecimento pedido, e a alocação de polos não consegue torná-lo mais lento com ganhos positivos. Peça um tempo de estabelecimento menor ou use o método do plano z.</translation>
    </message>
    <message>
        <source>The family must have between 1 and %1 plants (asked for %2).</source>
        <translation>A família deve ter entre 1 e %1 plantas (pedidas %2).</translation>
    </message>
    <message>
        <source>A plant of the family is invalid: %1</source>
        <translation>Uma planta da família é inválida: %1</translation>
    </message>
    <message>
        <source>DANGER: %1 of %2 patients in this range do not settle or are unstable with these gains (worst: %3). Do not use this design on a patient whose parameters are uncertain in this range; ask for a longer settling time.</source>
        <translation>PERIGO: %1 de %2 pacientes nesta faixa não se estabilizam ou ficam instáveis com estes ganhos (pior: %3). Não use este projeto em um paciente cujos parâmetros sejam incertos nesta faixa; peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>DANGER: for %1 of %2 patients the stimulator output wraps around (D/A out of range). Widen the D/A range or soften the design.</source>
        <translation>PERIGO: para %1 de %2 pacientes a saída do estimulador dá a volta (D/A fora da faixa). Amplie a faixa do D/A ou suavize o projeto.</translation>
    </message>
    <message>
        <source>Fatigue: the final fraction must be in (0, 1], and the fatigue time and duration positive.</source>
        <translation>Fadiga: a fração final deve estar em (0, 1], e o tempo de fadiga e a duração devem ser positivos.</translation>
    </message>
    <message>
        <source>This simulation does not model the D/A, but the controller asks for %1 V at t = %2 s, beyond the D/A range %3 .. %4 V: on the stimulator that output would wrap around. Simulate with the firmware preset to see what the device would do, and soften the design or widen the D/A range.</source>
        <translation>Esta simulação não modela o D/A, mas o controlador pede %1 V em t = %2 s, além da faixa do D/A de %3 .. %4 V: no estimulador essa saída daria a volta. Simule com a predefinição do firmware para ver o que o dispositivo faria, e suavize o projeto ou amplie a faixa do D/A.</translation>
    </message>
    <message>
        <source>The %1 range must be positive with its upper end at or above its lower end (got %L2 .. %L3).</source>
        <translation>A faixa de %1 deve ser positiva, com o limite superior maior ou igual ao inferior (recebido %L2 .. %L3).</translation>
    </message>
    <message>
        <source>%L1 % of the %2 patients meet the specification (settling within %L3 s, overshoot at most %L4 %, steady-state error at most %L5 % of the setpoint). Slowest settling: %L6 s (%7).</source>
        <translation>%L1 % dos %2 pacientes atendem à especificação (estabelecimento em até %L3 s, sobressinal de no máximo %L4 %, erro de regime de no máximo %L5 % da referência). Estabelecimento mais lento: %L6 s (%7).</translation>
    </message>
    <message>
        <source>The integral action keeps up: as the muscle's gain falls to %L1 % the force stays within %L2 of the setpoint (worst %L3 at t = %L4 s).</source>
        <translation>A ação integral acompanha: enquanto o ganho do músculo cai para %L1 %, a força fica a até %L2 da referência (pior %L3 em t = %L4 s).</translation>
    </message>
    <message>
        <source>The force drops behind the setpoint as the muscle tires: worst error %L1 at t = %L2 s, beyond the %L3 band. Consider a faster design, or shorter sessions.</source>
        <translation>A força fica abaixo da referência à medida que o músculo se cansa: pior erro %L1 em t = %L2 s, além da faixa de %L3. Considere um projeto mais rápido, ou sessões mais curtas.</translation>
    </message>
    <message>
        <source>The stimulus reaches its limit (or the D/A range) at t = %L1 s: from then on the controller cannot compensate further fatigue.</source>
        <translation>O estímulo atinge seu limite (ou a faixa do D/A) em t = %L1 s: a partir daí o controlador não consegue compensar mais fadiga.</translation>
    </message>
</context>
<context>
    <name>rehab::io</name>
    <message>
        <source>Line %1 of the CSV has a cell that is not a finite number: "%2".</source>
        <translation>A linha %1 do CSV tem uma célula que não é um número finito: "%2".</translation>
    </message>
    <message>
        <source>The CSV has %1 columns; at least %2 are needed.</source>
        <translation>O CSV tem %1 colunas; são necessárias pelo menos %2.</translation>
    </message>
    <message>
        <source>Line %1 of the CSV has %2 columns where the first data line has %3.</source>
        <translation>A linha %1 do CSV tem %2 colunas, enquanto a primeira linha de dados tem %3.</translation>
    </message>
    <message>
        <source>The CSV has no data rows.</source>
        <translation>O CSV não tem linhas de dados.</translation>
    </message>
    <message>
        <source>Cannot open %1: %2.</source>
        <translation>Não foi possível abrir %1: %2.</translation>
    </message>
    <message>
        <source>%1 is larger than 512 MiB; split the recording.</source>
        <translation>%1 é maior que 512 MiB; divida o registro.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2.</source>
        <translation>Não foi possível gravar %1: %2.</translation>
    </message>
    <message>
        <source>Cannot save %1: %2.</source>
        <translation>Não foi possível salvar %1: %2.</translation>
    </message>
    <message>
        <source>This is not a patient file: the JSON is malformed (%1 at byte %2).</source>
        <translation>Este não é um arquivo de paciente: o JSON está malformado (%1 no byte %2).</translation>
    </message>
    <message>
        <source>This is not a patient file of Rehab Control Workbench (no "format": "%1").</source>
        <translation>Este não é um arquivo de paciente do Rehab Control Workbench (sem "format": "%1").</translation>
    </message>
    <message>
        <source>This patient file was written by a newer version of Rehab Control Workbench (file format %1; this version reads up to %2). Update the program to open it.</source>
        <translation>Este arquivo de paciente foi gravado por uma versão mais nova do Rehab Control Workbench (formato %1; esta versão lê até o %2). Atualize o programa para abri-lo.</translation>
    </message>
    <message>
        <source>This patient file has no valid format version.</source>
        <translation>Este arquivo de paciente não tem uma versão de formato válida.</translation>
    </message>
    <message>
        <source>The patient file has no number for "%1".</source>
        <translation>O arquivo de paciente não tem um número para "%1".</translation>
    </message>
    <message>
        <source>The patient file holds invalid parameters: %1</source>
        <translation>O arquivo de paciente contém parâmetros inválidos: %1</translation>
    </message>
    <message>
        <source>Cannot open the patient file %1: %2.</source>
        <translation>Não foi possível abrir o arquivo de paciente %1: %2.</translation>
    </message>
    <message>
        <source>%1 is too large to be a patient file.</source>
        <translation>%1 é grande demais para ser um arquivo de paciente.</translation>
    </message>
    <message>
        <source>Not a chair file: the JSON is invalid (%1).</source>
        <translation>Não é um arquivo de cadeira: o JSON é inválido (%1).</translation>
    </message>
    <message>
        <source>Not a chair file: "format" must be "%1".</source>
        <translation>Não é um arquivo de cadeira: "format" deve ser "%1".</translation>
    </message>
    <message>
        <source>The chair file has no valid "version".</source>
        <translation>O arquivo de cadeira não tem "version" válida.</translation>
    </message>
    <message>
        <source>The chair file is version %1; this workbench reads up to version %2. Update the workbench.</source>
        <translation>O arquivo de cadeira é da versão %1; esta bancada lê até a versão %2. Atualize a bancada.</translation>
    </message>
    <message>
        <source>The chair file has an unknown parameter "%1".</source>
        <translation>O arquivo de cadeira tem um parâmetro desconhecido "%1".</translation>
    </message>
    <message>
        <source>The chair file's parameter "%1" is not a number.</source>
        <translation>O parâmetro "%1" do arquivo de cadeira não é um número.</translation>
    </message>
    <message>
        <source>The chair file's %1 = %2 is outside %3 .. %4 %5.</source>
        <translation>No arquivo de cadeira, %1 = %2 está fora de %3 .. %4 %5.</translation>
    </message>
    <message>
        <source>The chair file's sip-and-puff parameters are inconsistent: %1</source>
        <translation>Os parâmetros de sopro e sucção do arquivo de cadeira são inconsistentes: %1</translation>
    </message>
    <message>
        <source>Cannot read the chair file %1: %2.</source>
        <translation>Não foi possível ler o arquivo de cadeira %1: %2.</translation>
    </message>
    <message>
        <source>Cannot write the chair file %1: %2.</source>
        <translation>Não foi possível gravar o arquivo de cadeira %1: %2.</translation>
    </message>
    <message>
        <source>The chair file's motor "%1" needs a positive gain (rad/s per V) and time constant (s).</source>
        <translation>O motor "%1" do arquivo da cadeira precisa de ganho (rad/s por V) e constante de tempo (s) positivos.</translation>
    </message>
    <message>
        <source>The chair file's controller of motor "%1" must be "p", "pi" or "pid".</source>
        <translation>O controlador do motor "%1" do arquivo da cadeira deve ser "p", "pi" ou "pid".</translation>
    </message>
</context>
<context>
    <name>rehab::wheelchair</name>
    <message>
        <source>The command list is empty; write it as forward@0,left@3,stop@5.</source>
        <translation>A lista de comandos está vazia; escreva-a como forward@0,left@3,stop@5.</translation>
    </message>
    <message>
        <source>"%1" is not COMMAND@SECONDS with COMMAND one of stop, forward, backward, left, right and SECONDS &gt;= 0.</source>
        <translation>"%1" não é COMANDO@SEGUNDOS, com COMANDO um de stop, forward, backward, left, right e SEGUNDOS &gt;= 0.</translation>
    </message>
    <message>
        <source>The command times must not decrease ("%1" comes after %2 s).</source>
        <translation>Os tempos dos comandos não podem diminuir ("%1" vem depois de %2 s).</translation>
    </message>
    <message>
        <source>The control period must be between 0 and 0.1 s (the paper's DSP runs at 1 ms).</source>
        <translation>O período de controle deve estar entre 0 e 0,1 s (o DSP do artigo roda a 1 ms).</translation>
    </message>
    <message>
        <source>The simulated duration must be between 0 and 3600 s.</source>
        <translation>A duração simulada deve estar entre 0 e 3600 s.</translation>
    </message>
    <message>
        <source>The simulation would take more than 20 million steps: shorten it or use a longer period.</source>
        <translation>A simulação levaria mais de 20 milhões de passos: encurte-a ou use um período maior.</translation>
    </message>
    <message>
        <source>The trace spacing must be at least 0 s.</source>
        <translation>O espaçamento do registro deve ser de pelo menos 0 s.</translation>
    </message>
    <message>
        <source>The cruise speed, reverse speed and turn rate must be at least 0.</source>
        <translation>A velocidade de cruzeiro, a velocidade de ré e a taxa de giro devem ser pelo menos 0.</translation>
    </message>
    <message>
        <source>The speed-loop gains must be finite numbers.</source>
        <translation>Os ganhos da malha de velocidade devem ser números finitos.</translation>
    </message>
    <message>
        <source>The simulation diverged at t = %1 s: the speed-loop gains are unstable.</source>
        <translation>A simulação divergiu em t = %1 s: os ganhos da malha de velocidade são instáveis.</translation>
    </message>
    <message>
        <source>The time, voltage and speed columns have different lengths.</source>
        <translation>As colunas de tempo, tensão e velocidade têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The record is too short (%1 samples): record at least %2 samples covering the step and the settled speed.</source>
        <translation>O registro é curto demais (%1 amostras): registre pelo menos %2 amostras cobrindo o degrau e a velocidade estabilizada.</translation>
    </message>
    <message>
        <source>Row %1 has a value that is not a finite number.</source>
        <translation>A linha %1 tem um valor que não é um número finito.</translation>
    </message>
    <message>
        <source>The time column must increase on every row (row %1 does not).</source>
        <translation>A coluna de tempo deve crescer em todas as linhas (a linha %1 não cresce).</translation>
    </message>
    <message>
        <source>The samples are not equally spaced (row %1: %2 s instead of %3 s): resample the record at a constant rate first.</source>
        <translation>As amostras não são igualmente espaçadas (linha %1: %2 s em vez de %3 s): primeiro reamostre o registro a uma taxa constante.</translation>
    </message>
    <message>
        <source>The filter cut-off must be a positive frequency in Hz (or 0 for no filter).</source>
        <translation>A frequência de corte do filtro deve ser uma frequência positiva em Hz (ou 0 para não filtrar).</translation>
    </message>
    <message>
        <source>The filter cut-off %1 Hz is not below half the sampling rate (%2 Hz): lower it, or use 0 to skip the filter.</source>
        <translation>A frequência de corte de %1 Hz não está abaixo da metade da taxa de amostragem (%2 Hz): diminua-a, ou use 0 para não filtrar.</translation>
    </message>
    <message>
        <source>The input voltage is constant: the record has no step to identify from.</source>
        <translation>A tensão de entrada é constante: o registro não tem degrau a partir do qual identificar.</translation>
    </message>
    <message>
        <source>The step comes too close to the end of the record (%1 samples after it): record the response until the speed settles.</source>
        <translation>O degrau está perto demais do fim do registro (%1 amostras depois dele): registre a resposta até a velocidade estabilizar.</translation>
    </message>
    <message>
        <source>The measured speed is constant: the motor did not respond (check the wiring and the column order: time, voltage, speed).</source>
        <translation>A velocidade medida é constante: o motor não respondeu (verifique a ligação e a ordem das colunas: tempo, tensão, velocidade).</translation>
    </message>
    <message>
        <source>The response does not look like a stable first-order step (ARX pole a = %1): check that the record is a single voltage step with the speed settling afterwards.</source>
        <translation>A resposta não parece um degrau estável de primeira ordem (polo ARX a = %1): verifique se o registro é um único degrau de tensão com a velocidade estabilizando depois.</translation>
    </message>
    <message>
        <source>The record ends %1 s after the step, less than 3 time constants (T = %2 s): the gain is extrapolated; record longer.</source>
        <translation>O registro termina %1 s após o degrau, menos de 3 constantes de tempo (T = %2 s): o ganho é extrapolado; registre por mais tempo.</translation>
    </message>
    <message>
        <source>The time constant (%1 s) is close to the sampling period (%2 s): sample faster.</source>
        <translation>A constante de tempo (%1 s) está próxima do período de amostragem (%2 s): amostre mais rápido.</translation>
    </message>
    <message>
        <source>The motor's bandwidth is close to the filter cut-off (%1 Hz): raise the cut-off.</source>
        <translation>A banda passante do motor está próxima da frequência de corte do filtro (%1 Hz): aumente a frequência de corte.</translation>
    </message>
    <message>
        <source>The fit is poor (NRMSE %1 %): the motor may not be first order, or the record is noisy.</source>
        <translation>O ajuste é ruim (NRMSE %1 %): o motor pode não ser de primeira ordem, ou o registro tem muito ruído.</translation>
    </message>
    <message>
        <source>The CSV needs three columns: time [s], input voltage [V], wheel speed.</source>
        <translation>O CSV precisa de três colunas: tempo [s], tensão de entrada [V], velocidade da roda.</translation>
    </message>
    <message>
        <source>The wheel radius must be positive (in metres, e.g. 0.17).</source>
        <translation>O raio da roda deve ser positivo (em metros, por exemplo 0,17).</translation>
    </message>
    <message>
        <source>The distance between the wheels must be positive (in metres, e.g. 0.56).</source>
        <translation>A distância entre as rodas deve ser positiva (em metros, por exemplo 0,56).</translation>
    </message>
    <message>
        <source>The gear ratio must be positive (motor turns per wheel turn).</source>
        <translation>A relação de redução deve ser positiva (voltas do motor por volta da roda).</translation>
    </message>
    <message>
        <source>A motor time constant must be positive (in seconds).</source>
        <translation>A constante de tempo de um motor deve ser positiva (em segundos).</translation>
    </message>
    <message>
        <source>A motor gain must be positive (rad/s per volt).</source>
        <translation>O ganho de um motor deve ser positivo (rad/s por volt).</translation>
    </message>
    <message>
        <source>The PWM voltage limit must be positive.</source>
        <translation>O limite de tensão do PWM deve ser positivo.</translation>
    </message>
    <message>
        <source>The speed and turn-rate limits must be positive.</source>
        <translation>Os limites de velocidade e de taxa de giro devem ser positivos.</translation>
    </message>
    <message>
        <source>The acceleration limits must be positive.</source>
        <translation>Os limites de aceleração devem ser positivos.</translation>
    </message>
    <message>
        <source>The full scale of the flow sensor must be positive.</source>
        <translation>O fundo de escala do sensor de fluxo deve ser positivo.</translation>
    </message>
    <message>
        <source>The threshold must be a fraction of the full scale between 0 and 1 (default 0.2).</source>
        <translation>O limiar deve ser uma fração do fundo de escala entre 0 e 1 (padrão 0,2).</translation>
    </message>
    <message>
        <source>The hysteresis must be at least 0 and below the threshold (default 0.05).</source>
        <translation>A histerese deve ser pelo menos 0 e abaixo do limiar (padrão 0,05).</translation>
    </message>
    <message>
        <source>The window tolerance must be positive (default 0.2 s).</source>
        <translation>A tolerância das janelas deve ser positiva (padrão 0,2 s).</translation>
    </message>
    <message>
        <source>The pulse windows must increase: short &lt; medium &lt; long (default 0.5, 1.0, 1.5 s).</source>
        <translation>As janelas de pulso devem crescer: curta &lt; média &lt; longa (padrão 0,5; 1,0; 1,5 s).</translation>
    </message>
    <message>
        <source>With a tolerance of %1 s the windows %2, %3 and %4 s overlap or start at 0: use a smaller tolerance or spread the windows.</source>
        <translation>Com uma tolerância de %1 s as janelas de %2, %3 e %4 s se sobrepõem ou começam em 0: use uma tolerância menor ou afaste as janelas.</translation>
    </message>
    <message>
        <source>The minimum gap must be at least 0 and shorter than the shortest pulse.</source>
        <translation>O intervalo mínimo deve ser pelo menos 0 e menor que o pulso mais curto.</translation>
    </message>
    <message>
        <source>The baseline time constant must be at least 0 s (0 turns drift tracking off).</source>
        <translation>A constante de tempo da linha de base deve ser de pelo menos 0 s (0 desliga o acompanhamento da deriva).</translation>
    </message>
    <message>
        <source>The time and flow columns have different lengths.</source>
        <translation>As colunas de tempo e de fluxo têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The flow recording has fewer than two samples.</source>
        <translation>O registro de fluxo tem menos de duas amostras.</translation>
    </message>
    <message>
        <source>Row %1 of the flow recording is not a finite number.</source>
        <translation>A linha %1 do registro de fluxo não é um número finito.</translation>
    </message>
    <message>
        <source>%1 of %2 s is shorter than the shortest window (%3 s): noise or a glitch.</source>
        <translation>%1 de %2 s é mais curto que a janela mais curta (%3 s): ruído ou falha.</translation>
    </message>
    <message>
        <source>%1 of %2 s is longer than the longest window (%3 s).</source>
        <translation>%1 de %2 s é mais longo que a janela mais longa (%3 s).</translation>
    </message>
    <message>
        <source>%1 of %2 s falls between two windows.</source>
        <translation>%1 de %2 s cai entre duas janelas.</translation>
    </message>
    <message>
        <source>%1 still going when the recording ended at %2 s.</source>
        <translation>%1 ainda em curso quando o registro terminou em %2 s.</translation>
    </message>
    <message>
        <source>The speed loop's sampling period must be between 0 and 0.1 s.</source>
        <translation>O período de amostragem da malha de velocidade deve estar entre 0 e 0,1 s.</translation>
    </message>
    <message>
        <source>The motor model needs a positive gain and time constant.</source>
        <translation>O modelo do motor precisa de ganho e constante de tempo positivos.</translation>
    </message>
    <message>
        <source>The step needs a finite size, a positive PWM limit and at most 2 million samples.</source>
        <translation>O degrau precisa de amplitude finita, limite de PWM positivo e no máximo 2 milhões de amostras.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets</name>
    <message>
        <source>The stimulator output would jump from one extreme to the other.</source>
        <translation>A saída do estimulador saltaria de um extremo ao outro.</translation>
    </message>
    <message>
        <source>The loop is unstable: the force would grow out of control.</source>
        <translation>A malha é instável: a força cresceria sem controle.</translation>
    </message>
    <message>
        <source>These gains cannot be sent to the stimulator: one of them is negative.</source>
        <translation>Estes ganhos não podem ser enviados ao estimulador: um deles é negativo.</translation>
    </message>
    <message>
        <source>The microcontroller cannot sample at exactly the requested period.</source>
        <translation>O microcontrolador não consegue amostrar exatamente no período pedido.</translation>
    </message>
    <message>
        <source>The microcontroller's timer cannot produce this sampling period.</source>
        <translation>O timer do microcontrolador não consegue produzir este período de amostragem.</translation>
    </message>
    <message>
        <source>The stimulator output reaches its limit: the response is slower than designed.</source>
        <translation>A saída do estimulador atinge o limite: a resposta fica mais lenta que o projetado.</translation>
    </message>
    <message>
        <source>The force signal goes beyond what the sensor input can measure.</source>
        <translation>O sinal de força vai além do que a entrada do sensor consegue medir.</translation>
    </message>
    <message>
        <source>The converter is too coarse for the precision asked for.</source>
        <translation>O conversor é grosseiro demais para a precisão pedida.</translation>
    </message>
    <message>
        <source>A gain is too small for the microcontroller's number format.</source>
        <translation>Um ganho é pequeno demais para o formato numérico do microcontrolador.</translation>
    </message>
    <message>
        <source>The force has not settled by the end of the simulation.</source>
        <translation>A força não se estabeleceu até o fim da simulação.</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Observação</translation>
    </message>
    <message>
        <source>Digital, z-plane pole-zero cancellation</source>
        <translation>Digital, cancelamento polo-zero no plano z</translation>
    </message>
    <message>
        <source>Analog pole placement (Astrom &amp; Hagglund)</source>
        <translation>Alocação de polos analógica (Åström &amp; Hägglund)</translation>
    </message>
    <message>
        <source>on the error</source>
        <translation>sobre o erro</translation>
    </message>
    <message>
        <source>on the measurement (as the firmware)</source>
        <translation>sobre a medição (como o firmware)</translation>
    </message>
    <message>
        <source>double precision (64 bits)</source>
        <translation>precisão dupla (64 bits)</translation>
    </message>
    <message>
        <source>single precision (32-bit float, as the PIC)</source>
        <translation>precisão simples (float de 32 bits, como o PIC)</translation>
    </message>
    <message>
        <source>wraps around (as the firmware)</source>
        <translation>dá a volta (como o firmware)</translation>
    </message>
    <message>
        <source>held at the limit</source>
        <translation>mantido no limite</translation>
    </message>
    <message>
        <source>negative (%1): cannot be sent</source>
        <translation>negativo (%1): não pode ser enviado</translation>
    </message>
    <message>
        <source>not representable</source>
        <translation>não representável</translation>
    </message>
    <message>
        <source>Final value y_f: the last sample of the simulated response.</source>
        <translation>Valor final y_f: a última amostra da resposta simulada.</translation>
    </message>
    <message>
        <source>Rise time: from the first crossing of %1 % to the first crossing of %2 % of the way from the start to y_f, interpolated between samples.</source>
        <translation>Tempo de subida: da primeira passagem por %1 % à primeira passagem por %2 % do caminho entre o início e y_f, interpolado entre amostras.</translation>
    </message>
    <message>
        <source>Settling time: the first instant after which every sample stays within ±%1 % of y_f (relative to the change from the start to y_f).</source>
        <translation>Tempo de estabelecimento: o primeiro instante a partir do qual todas as amostras ficam dentro de ±%1 % de y_f (relativo à variação entre o início e y_f).</translation>
    </message>
    <message>
        <source>Overshoot: (peak − y_f) / (y_f − start) × 100 %, and 0 when the peak does not exceed y_f.</source>
        <translation>Sobressinal: (pico − y_f) / (y_f − início) × 100 %, e 0 quando o pico não passa de y_f.</translation>
    </message>
    <message>
        <source>Steady-state error: setpoint − y_f.</source>
        <translation>Erro em regime permanente: referência − y_f.</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>z-plane</source>
        <translation>plano z</translation>
    </message>
    <message>
        <source>analog</source>
        <translation>analógico</translation>
    </message>
    <message>
        <source>%1 · %2, te = %3 s</source>
        <translation>%1 · %2, te = %3 s</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Force signal y [V]</source>
        <translation>Sinal de força y [V]</translation>
    </message>
    <message>
        <source>Settling band ±%1 %</source>
        <translation>Faixa de estabelecimento ±%1 %</translation>
    </message>
    <message>
        <source>Setpoint</source>
        <translation>Referência</translation>
    </message>
    <message>
        <source>y(t): %1</source>
        <translation>y(t): %1</translation>
    </message>
    <message>
        <source>Rise time %1 s</source>
        <translation>Tempo de subida %1 s</translation>
    </message>
    <message>
        <source>Settling time %1 s</source>
        <translation>Tempo de estabelecimento %1 s</translation>
    </message>
    <message>
        <source>Peak %1 V (%2 % overshoot)</source>
        <translation>Pico %1 V (sobressinal de %2 %)</translation>
    </message>
    <message>
        <source>Controller output u [V]</source>
        <translation>Saída do controlador u [V]</translation>
    </message>
    <message>
        <source>D/A range %1 .. %2 V</source>
        <translation>Faixa do D/A %1 .. %2 V</translation>
    </message>
    <message>
        <source>D/A lower limit</source>
        <translation>Limite inferior do D/A</translation>
    </message>
    <message>
        <source>Stimulator output after the D/A</source>
        <translation>Saída do estimulador após o D/A</translation>
    </message>
    <message>
        <source>u(t): PID output</source>
        <translation>u(t): saída do PID</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>Página %1</translation>
    </message>
    <message>
        <source>not simulated (ideal)</source>
        <translation>não simulado (ideal)</translation>
    </message>
    <message>
        <source>%1 bits over %2 .. %3 V, code offset %4, out of range: %5</source>
        <translation>%1 bits em %2 .. %3 V, deslocamento de código %4, fora da faixa: %5</translation>
    </message>
    <message>
        <source>Cannot write the report to %1: %2. Choose another folder.</source>
        <translation>Não foi possível gravar o relatório em %1: %2. Escolha outra pasta.</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(sem nome)</translation>
    </message>
    <message>
        <source>EENM-PID report: %1</source>
        <translation>Relatório EENM-PID: %1</translation>
    </message>
    <message>
        <source>Cannot start the PDF for %1.</source>
        <translation>Não foi possível iniciar o PDF para %1.</translation>
    </message>
    <message>
        <source>Rehab Control Workbench %1 · %2 · %3</source>
        <translation>Rehab Control Workbench %1 · %2 · %3</translation>
    </message>
    <message>
        <source>EENM-PID report</source>
        <translation>Relatório EENM-PID</translation>
    </message>
    <message>
        <source>Digital PID for neuromuscular electrical stimulation · %1 · Rehab Control Workbench %2</source>
        <translation>PID digital para estimulação elétrica neuromuscular · %1 · Rehab Control Workbench %2</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nenhum)</translation>
    </message>
    <message>
        <source>Static gain β</source>
        <translation>Ganho estático β</translation>
    </message>
    <message>
        <source>%1 N·s</source>
        <translation>%1 N·s</translation>
    </message>
    <message>
        <source>Damping ξ</source>
        <translation>Amortecimento ξ</translation>
    </message>
    <message>
        <source>Natural frequency ωn</source>
        <translation>Frequência natural ωn</translation>
    </message>
    <message>
        <source>%1 rad/s</source>
        <translation>%1 rad/s</translation>
    </message>
    <message>
        <source>Muscle model G(s)</source>
        <translation>Modelo muscular G(s)</translation>
    </message>
    <message>
        <source>β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)</source>
        <translation>β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Observações</translation>
    </message>
    <message>
        <source>Specifications and method</source>
        <translation>Especificações e método</translation>
    </message>
    <message>
        <source>Microcontroller clock</source>
        <translation>Frequência do microcontrolador</translation>
    </message>
    <message>
        <source>%1 MHz</source>
        <translation>%1 MHz</translation>
    </message>
    <message>
        <source>Sampling time Ts</source>
        <translation>Tempo de amostragem Ts</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Desired settling time</source>
        <translation>Tempo de estabelecimento desejado</translation>
    </message>
    <message>
        <source>Design method</source>
        <translation>Método de projeto</translation>
    </message>
    <message>
        <source>Method parameters</source>
        <translation>Parâmetros do método</translation>
    </message>
    <message>
        <source>ψ = %1</source>
        <translation>ψ = %1</translation>
    </message>
    <message>
        <source>overshoot %1 %, α = %2</source>
        <translation>sobressinal %1 %, α = %2</translation>
    </message>
    <message>
        <source>Precision for sizing</source>
        <translation>Precisão para o dimensionamento</translation>
    </message>
    <message>
        <source>%1 % of the setpoint</source>
        <translation>%1 % da referência</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulação</translation>
    </message>
    <message>
        <source>%1 s, step of %2 V</source>
        <translation>%1 s, degrau de %2 V</translation>
    </message>
    <message>
        <source>Derivative</source>
        <translation>Derivada</translation>
    </message>
    <message>
        <source>Arithmetic</source>
        <translation>Aritmética</translation>
    </message>
    <message>
        <source>A/D converter</source>
        <translation>Conversor A/D</translation>
    </message>
    <message>
        <source>D/A converter</source>
        <translation>Conversor D/A</translation>
    </message>
    <message>
        <source>Gains as the firmware reads them</source>
        <translation>Ganhos como o firmware os lê</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sim</translation>
    </message>
    <message>
        <source>no</source>
        <translation>não</translation>
    </message>
    <message>
        <source>Sampling at the timer's real period</source>
        <translation>Amostragem no período real do timer</translation>
    </message>
    <message>
        <source>Settling band</source>
        <translation>Faixa de estabelecimento</translation>
    </message>
    <message>
        <source>±%1 %</source>
        <translation>±%1 %</translation>
    </message>
    <message>
        <source>PID gains</source>
        <translation>Ganhos do PID</translation>
    </message>
    <message>
        <source>%1    (%2%3)</source>
        <translation>%1    (%2%3)</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source> 1/s</source>
        <translation> 1/s</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Ti = Kp/Ki</source>
        <translation>Ti = Kp/Ki</translation>
    </message>
    <message>
        <source>Td = Kd/Kp</source>
        <translation>Td = Kd/Kp</translation>
    </message>
    <message>
        <source>Ts</source>
        <translation>Ts</translation>
    </message>
    <message>
        <source>The first column is the 11-character form the stimulator's firmware receives; the value in parentheses is the full-precision result.</source>
        <translation>A primeira coluna é a forma de 11 caracteres que o firmware do estimulador recebe; o valor entre parênteses é o resultado com precisão completa.</translation>
    </message>
    <message>
        <source>No design: %1</source>
        <translation>Sem projeto: %1</translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation>Resposta ao degrau simulada</translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation>Tempo de subida (%1-%2 %)</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation>Tempo de estabelecimento (±%1 %)</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>não estabelecido</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>Peak</source>
        <translation>Pico</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 em %2</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Final value</source>
        <translation>Valor final</translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation>Erro em regime permanente</translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation>Faixa do sinal de força</translation>
    </message>
    <message>
        <source>%1 to %2 V</source>
        <translation>%1 a %2 V</translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation>Faixa da saída do controlador</translation>
    </message>
    <message>
        <source>Definitions</source>
        <translation>Definições</translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation>Implementação digital</translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation>Bits necessários no A/D</translation>
    </message>
    <message>
        <source>%1 (log2(range / precision) = %2, thesis eq. 2.7)</source>
        <translation>%1 (log2(faixa / precisão) = %2, eq. 2.7 da dissertação)</translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation>Bits necessários no D/A</translation>
    </message>
    <message>
        <source>%1 (log2(range × static gain / precision) = %2, thesis eq. 2.8)</source>
        <translation>%1 (log2(faixa × ganho estático / precisão) = %2, eq. 2.8 da dissertação)</translation>
    </message>
    <message>
        <source>Word length</source>
        <translation>Comprimento de palavra</translation>
    </message>
    <message>
        <source>%1 bits: the smallest value %2 = %3 = 2^%4 needs %5 mantissa bits plus a sign bit</source>
        <translation>%1 bits: o menor valor %2 = %3 = 2^%4 precisa de %5 bits de mantissa mais um bit de sinal</translation>
    </message>
    <message>
        <source>Fits 32-bit float</source>
        <translation>Cabe em float de 32 bits</translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation>Incrementos N do Timer 0</translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation>Prescaler / código T0CON</translation>
    </message>
    <message>
        <source>1:%1 / %2 (T0CON = 0x80 + code)</source>
        <translation>1:%1 / %2 (T0CON = 0x80 + código)</translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation>Período de amostragem real</translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation>Timer 0</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation>Nenhum aviso: o projeto pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Gráficos</translation>
    </message>
    <message>
        <source>Figure 1. Force signal y(t) of the simulated digital loop, with the setpoint, the settling band and the rise-time, settling-time and peak markers.</source>
        <translation>Figura 1. Sinal de força y(t) da malha digital simulada, com a referência, a faixa de estabelecimento e os marcadores de tempo de subida, tempo de estabelecimento e pico.</translation>
    </message>
    <message>
        <source>Figure 2. Controller output u(t) with the D/A converter's range.</source>
        <translation>Figura 2. Saída do controlador u(t) com a faixa do conversor D/A.</translation>
    </message>
    <message>
        <source>Configuration</source>
        <translation>Configuração</translation>
    </message>
    <message>
        <source>Software version</source>
        <translation>Versão do software</translation>
    </message>
    <message>
        <source>Report date</source>
        <translation>Data do relatório</translation>
    </message>
    <message>
        <source>SHA-256 of the configuration</source>
        <translation>SHA-256 da configuração</translation>
    </message>
    <message>
        <source>The SHA-256 identifies every input of this study (patient, specifications, method and simulation options); the same configuration always gives the same digest.</source>
        <translation>O SHA-256 identifica todas as entradas deste estudo (paciente, especificações, método e opções de simulação); a mesma configuração sempre gera o mesmo resumo.</translation>
    </message>
    <message>
        <source>Could not finish the PDF for %1.</source>
        <translation>Não foi possível concluir o PDF para %1.</translation>
    </message>
    <message>
        <source>Nominal patient</source>
        <translation>Paciente nominal</translation>
    </message>
    <message>
        <source>Worst: %1</source>
        <translation>Pior: %1</translation>
    </message>
    <message>
        <source>β ±%1 %, ξ ±%2 %, ωn ±%3 %</source>
        <translation>β ±%1 %, ξ ±%2 %, ωn ±%3 %</translation>
    </message>
    <message>
        <source>grid of %1 points per parameter, %2 patients</source>
        <translation>grade de %1 pontos por parâmetro, %2 pacientes</translation>
    </message>
    <message>
        <source>Monte Carlo, %1 patients, seed %2</source>
        <translation>Monte Carlo, %1 pacientes, semente %2</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>(no finite value)</source>
        <translation>(nenhum valor finito)</translation>
    </message>
    <message>
        <source>min %1 · p5 %2 · median %3 · p95 %4 · max %5</source>
        <translation>mín %1 · p5 %2 · mediana %3 · p95 %4 · máx %5</translation>
    </message>
    <message>
        <source>Envelope of %1 patients (min .. max)</source>
        <translation>Envoltória de %1 pacientes (mín .. máx)</translation>
    </message>
    <message>
        <source>Settling time [s]</source>
        <translation>Tempo de acomodação [s]</translation>
    </message>
    <message>
        <source>Overshoot [%]</source>
        <translation>Sobressinal [%]</translation>
    </message>
    <message>
        <source>Meets the specification (%1)</source>
        <translation>Atende à especificação (%1)</translation>
    </message>
    <message>
        <source>Does not meet it (%1)</source>
        <translation>Não atende (%1)</translation>
    </message>
    <message>
        <source>Overshoot limit %1 %</source>
        <translation>Limite de sobressinal %1 %</translation>
    </message>
    <message>
        <source>Settling-time limit %1 s</source>
        <translation>Limite do tempo de acomodação %1 s</translation>
    </message>
    <message>
        <source>Setpoint r(t)</source>
        <translation>Referência r(t)</translation>
    </message>
    <message>
        <source>Force y(t)</source>
        <translation>Força y(t)</translation>
    </message>
    <message>
        <source>Worst error %1 at %2 s</source>
        <translation>Pior erro %1 em %2 s</translation>
    </message>
    <message>
        <source>Stimulus u [V]</source>
        <translation>Estímulo u [V]</translation>
    </message>
    <message>
        <source>Output limit %1 V</source>
        <translation>Limite de saída %1 V</translation>
    </message>
    <message>
        <source>D/A upper limit %1 V</source>
        <translation>Limite superior do D/A %1 V</translation>
    </message>
    <message>
        <source>Stimulus applied</source>
        <translation>Estímulo aplicado</translation>
    </message>
    <message>
        <source>Limit reached at %1 s</source>
        <translation>Limite atingido em %1 s</translation>
    </message>
    <message>
        <source>β / β at start</source>
        <translation>β / β no início</translation>
    </message>
    <message>
        <source>Muscle gain fraction</source>
        <translation>Fração do ganho muscular</translation>
    </message>
    <message>
        <source>Final fraction %1</source>
        <translation>Fração final %1</translation>
    </message>
    <message>
        <source>Cannot read the setpoint step "%1": write time:value, e.g. 30:0.8, 60:0.5 (seconds and volts).</source>
        <translation>Não foi possível ler o degrau de referência "%1": escreva tempo:valor, por exemplo 30:0.8, 60:0.5 (segundos e volts).</translation>
    </message>
    <message>
        <source>none, as the firmware: the limit acts after the D/A and the integral winds up</source>
        <translation>nenhum, como o firmware: o limite atua depois do D/A e a integral acumula (windup)</translation>
    </message>
    <message>
        <source>conditional integration</source>
        <translation>integração condicional</translation>
    </message>
    <message>
        <source>back-calculation</source>
        <translation>retrocálculo (back-calculation)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>Clinical output limit</source>
        <translation>Limite clínico de saída</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>none (the D/A range)</source>
        <translation>nenhum (a faixa do D/A)</translation>
    </message>
    <message>
        <source>Anti-windup</source>
        <translation>Anti-windup</translation>
    </message>
    <message>
        <source>Robustness</source>
        <translation>Robustez</translation>
    </message>
    <message>
        <source>The design above, kept fixed, simulated on a family of patients around this one: how it behaves on the patient you will really have.</source>
        <translation>O projeto acima, mantido fixo, simulado em uma família de pacientes em torno deste: como ele se comporta no paciente que você terá de fato.</translation>
    </message>
    <message>
        <source>Family</source>
        <translation>Família</translation>
    </message>
    <message>
        <source>Ranges</source>
        <translation>Faixas</translation>
    </message>
    <message>
        <source>β %1 .. %2 N·s, ξ %3 .. %4, ωn %5 .. %6 rad/s</source>
        <translation>β %1 .. %2 N·s, ξ %3 .. %4, ωn %5 .. %6 rad/s</translation>
    </message>
    <message>
        <source>Share meeting the specification</source>
        <translation>Parcela que atende à especificação</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Unstable or never settling</source>
        <translation>Instáveis ou que nunca se acomodam</translation>
    </message>
    <message>
        <source>D/A wrap-around</source>
        <translation>Estouro circular do D/A</translation>
    </message>
    <message>
        <source>Peak output [V]</source>
        <translation>Saída de pico [V]</translation>
    </message>
    <message>
        <source>Worst patient</source>
        <translation>Pior paciente</translation>
    </message>
    <message>
        <source>%1: settling %2 s, overshoot %3 %</source>
        <translation>%1: acomodação %2 s, sobressinal %3 %</translation>
    </message>
    <message>
        <source>Figure 3. Envelope (min .. max) of the force y(t) over the family, with the nominal patient, the worst patient and a few others.</source>
        <translation>Figura 3. Envoltória (mín .. máx) da força y(t) sobre a família, com o paciente nominal, o pior paciente e alguns outros.</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>Fadiga</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Perfil</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>exponential</source>
        <translation>exponencial</translation>
    </message>
    <message>
        <source>β falls to</source>
        <translation>β cai para</translation>
    </message>
    <message>
        <source>%1 % over %2 s</source>
        <translation>%1 % em %2 s</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sessão</translation>
    </message>
    <message>
        <source>Worst tracking error</source>
        <translation>Pior erro de seguimento</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%1 em %2 s</translation>
    </message>
    <message>
        <source>Figure 4. Force and setpoint while the muscle tires.</source>
        <translation>Figura 4. Força e referência enquanto o músculo fadiga.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::EenmTab</name>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation>&amp;Projetar e simular</translation>
    </message>
    <message>
        <source>Compute the PID gains and simulate the loop now (F5). This also happens by itself after every change.</source>
        <translation>Calcula os ganhos do PID e simula a malha agora (F5). Isso também acontece sozinho após cada alteração.</translation>
    </message>
    <message>
        <source>Add to c&amp;omparison</source>
        <translation>Adicionar à c&amp;omparação</translation>
    </message>
    <message>
        <source>Keep this response on the plots to compare it with other patients or designs (up to %1).</source>
        <translation>Mantém esta resposta nos gráficos para compará-la com outros pacientes ou projetos (até %1).</translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation>&amp;Limpar comparação</translation>
    </message>
    <message>
        <source>Remove the kept responses and the imported measurement from the plots.</source>
        <translation>Remove dos gráficos as respostas mantidas e a medição importada.</translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation>&amp;Restaurar zoom</translation>
    </message>
    <message>
        <source>Show all the data again (Ctrl+0, or double-click a plot).</source>
        <translation>Mostra todos os dados novamente (Ctrl+0, ou clique duplo em um gráfico).</translation>
    </message>
    <message>
        <source>Gains copied to the clipboard.</source>
        <translation>Ganhos copiados para a área de transferência.</translation>
    </message>
    <message>
        <source>Response kept for comparison (%1 of %2).</source>
        <translation>Resposta mantida para comparação (%1 de %2).</translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation>Medido: %1</translation>
    </message>
    <message>
        <source>Imported %1 measured samples from %2.</source>
        <translation>%1 amostras medidas importadas de %2.</translation>
    </message>
    <message>
        <source>There is no simulated response to export; fix the design first.</source>
        <translation>Não há resposta simulada para exportar; corrija o projeto primeiro.</translation>
    </message>
    <message>
        <source>Step response</source>
        <translation>Resposta ao degrau</translation>
    </message>
    <message>
        <source>Robustness</source>
        <translation>Robustez</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>Fadiga</translation>
    </message>
    <message>
        <source>Patient parameters identified from %1 (NRMSE %2 %).</source>
        <translation>Parâmetros do paciente identificados a partir de %1 (NRMSE %2 %).</translation>
    </message>
    <message>
        <source>Identify from recording</source>
        <translation>Identificar a partir de um registro</translation>
    </message>
    <message>
        <source>CSV files: time, stimulus, force (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV: tempo, estímulo, força (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot identify the patient</source>
        <translation>Não foi possível identificar o paciente</translation>
    </message>
    <message>
        <source>Stimulator</source>
        <translation>Estimulador</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::FatigueView</name>
    <message>
        <source>Fatigue scenario</source>
        <translation>Cenário de fadiga</translation>
    </message>
    <message>
        <source>Exponential</source>
        <translation>Exponencial</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <source>How the muscle's gain β falls over the session.</source>
        <translation>Como o ganho β do músculo cai ao longo da sessão.</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>Perfil:</translation>
    </message>
    <message>
        <source>β falls to this share of its value at the start.</source>
        <translation>β cai para esta parcela do seu valor inicial.</translation>
    </message>
    <message>
        <source>Final β:</source>
        <translation>β final:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Linear: the time at which β reaches its final value. Exponential: the time constant.</source>
        <translation>Linear: o instante em que β atinge o valor final. Exponencial: a constante de tempo.</translation>
    </message>
    <message>
        <source>Fatigue time:</source>
        <translation>Tempo de fadiga:</translation>
    </message>
    <message>
        <source>How long the simulated session lasts.</source>
        <translation>Quanto dura a sessão simulada.</translation>
    </message>
    <message>
        <source>Session:</source>
        <translation>Sessão:</translation>
    </message>
    <message>
        <source>e.g. 40:0.8, 80:1</source>
        <translation>p. ex. 40:0.8, 80:1</translation>
    </message>
    <message>
        <source>Optional setpoint changes as time:value pairs (seconds, volts); empty: hold the setpoint of the specifications.</source>
        <translation>Mudanças opcionais da referência como pares tempo:valor (segundos, volts); vazio: mantém a referência das especificações.</translation>
    </message>
    <message>
        <source>Setpoint steps:</source>
        <translation>Degraus de referência:</translation>
    </message>
    <message>
        <source>Run &amp;fatigue</source>
        <translation>Simular &amp;fadiga</translation>
    </message>
    <message>
        <source>Simulate the current design while the muscle tires.</source>
        <translation>Simula o projeto atual enquanto o músculo fadiga.</translation>
    </message>
    <message>
        <source>Set the scenario and press Run.</source>
        <translation>Defina o cenário e clique em Simular.</translation>
    </message>
    <message>
        <source>The patient or the design changed since this run: press Run again. The report leaves an out-of-date run out.</source>
        <translation>O paciente ou o projeto mudou desde esta simulação: simule de novo. O relatório omite uma simulação desatualizada.</translation>
    </message>
    <message>
        <source>Simulating the session…</source>
        <translation>Simulando a sessão…</translation>
    </message>
    <message>
        <source>Session of %1 s simulated in %2 ms.</source>
        <translation>Sessão de %1 s simulada em %2 ms.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::IdentifyDialog</name>
    <message>
        <source>Identify the patient from a recording</source>
        <translation>Identificar o paciente a partir de um registro</translation>
    </message>
    <message>
        <source>&amp;Apply to the patient</source>
        <translation>&amp;Aplicar ao paciente</translation>
    </message>
    <message>
        <source>Replace β, ξ and ωn of the patient with the fitted values; the name, ID and notes stay.</source>
        <translation>Substitui β, ξ e ωn do paciente pelos valores ajustados; nome, ID e observações permanecem.</translation>
    </message>
    <message>
        <source>&amp;Keep the patient as is</source>
        <translation>&amp;Manter o paciente como está</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Force / stimulus</source>
        <translation>Força / estímulo</translation>
    </message>
    <message>
        <source>Stimulus</source>
        <translation>Estímulo</translation>
    </message>
    <message>
        <source>Recorded force: %1</source>
        <translation>Força registrada: %1</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Resíduo</translation>
    </message>
    <message>
        <source>This recording cannot support a fit: %1</source>
        <translation>Este registro não permite um ajuste: %1</translation>
    </message>
    <message>
        <source>The recording %1 cannot support a fit: %2</source>
        <translation>O registro %1 não permite um ajuste: %2</translation>
    </message>
    <message>
        <source>Fitted model (NRMSE %1 %)</source>
        <translation>Modelo ajustado (NRMSE %1 %)</translation>
    </message>
    <message>
        <source>Residual force − model</source>
        <translation>Resíduo força − modelo</translation>
    </message>
    <message>
        <source>good fit</source>
        <translation>bom ajuste</translation>
    </message>
    <message>
        <source>usable fit, check the plot</source>
        <translation>ajuste utilizável, confira o gráfico</translation>
    </message>
    <message>
        <source>poor fit: the model does not explain this recording</source>
        <translation>ajuste ruim: o modelo não explica este registro</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;, %2 samples.&lt;br&gt;Fitted: β = &lt;b&gt;%3&lt;/b&gt; N·s, ξ = &lt;b&gt;%4&lt;/b&gt;, ωn = &lt;b&gt;%5&lt;/b&gt; rad/s (now β = %6, ξ = %7, ωn = %8).&lt;br&gt;NRMSE = &lt;b&gt;%9 %&lt;/b&gt; (%10), %11 iterations.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;, %2 amostras.&lt;br&gt;Ajustado: β = &lt;b&gt;%3&lt;/b&gt; N·s, ξ = &lt;b&gt;%4&lt;/b&gt;, ωn = &lt;b&gt;%5&lt;/b&gt; rad/s (atual β = %6, ξ = %7, ωn = %8).&lt;br&gt;NRMSE = &lt;b&gt;%9 %&lt;/b&gt; (%10), %11 iterações.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::MainWindow</name>
    <message>
        <source>Patient files (*.json);;All files (*)</source>
        <translation>Arquivos de paciente (*.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>EENM-PID</source>
        <translation>EENM-PID</translation>
    </message>
    <message>
        <source>Design the digital PID of the neuromuscular electrical stimulator.</source>
        <translation>Projete o PID digital do estimulador elétrico neuromuscular.</translation>
    </message>
    <message>
        <source>Designed and simulated in %1 ms</source>
        <translation>Projetado e simulado em %1 ms</translation>
    </message>
    <message>
        <source>Cannot design: see the results</source>
        <translation>Não foi possível projetar: veja os resultados</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;Novo paciente</translation>
    </message>
    <message>
        <source>Start a new patient with the average muscle parameters.</source>
        <translation>Começa um novo paciente com os parâmetros musculares médios.</translation>
    </message>
    <message>
        <source>&amp;Open patient…</source>
        <translation>&amp;Abrir paciente…</translation>
    </message>
    <message>
        <source>Open a patient file.</source>
        <translation>Abre um arquivo de paciente.</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;recente</translation>
    </message>
    <message>
        <source>&amp;Save patient</source>
        <translation>&amp;Salvar paciente</translation>
    </message>
    <message>
        <source>Save the patient to its file.</source>
        <translation>Salva o paciente no seu arquivo.</translation>
    </message>
    <message>
        <source>Save patient &amp;as…</source>
        <translation>Salvar paciente &amp;como…</translation>
    </message>
    <message>
        <source>Save the patient to a new file.</source>
        <translation>Salva o paciente em um novo arquivo.</translation>
    </message>
    <message>
        <source>&amp;Import measured response (CSV)…</source>
        <translation>&amp;Importar resposta medida (CSV)…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Overlay a measured force recording (columns t and y) on the plot.</source>
        <translation>Sobrepõe ao gráfico um registro de força medido (colunas t e y).</translation>
    </message>
    <message>
        <source>Export &amp;data (CSV)…</source>
        <translation>Exportar &amp;dados (CSV)…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Save the simulated t, r, y, u, u applied and e as CSV.</source>
        <translation>Salva t, r, y, u, u aplicado e e simulados em CSV.</translation>
    </message>
    <message>
        <source>Export &amp;plot…</source>
        <translation>Exportar &amp;gráfico…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>Save the force plot as PNG, SVG or PDF.</source>
        <translation>Salva o gráfico de força em PNG, SVG ou PDF.</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)…</source>
        <translation>Exportar &amp;relatório (PDF)…</translation>
    </message>
    <message>
        <source>Write the PDF report for the patient's record.</source>
        <translation>Gera o relatório em PDF para o prontuário do paciente.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Sa&amp;ir</translation>
    </message>
    <message>
        <source>Close the workbench.</source>
        <translation>Fecha a bancada.</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>&amp;Projeto</translation>
    </message>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation>&amp;Projetar e simular</translation>
    </message>
    <message>
        <source>Compute the gains and simulate now.</source>
        <translation>Calcula os ganhos e simula agora.</translation>
    </message>
    <message>
        <source>&amp;Copy gains</source>
        <translation>&amp;Copiar ganhos</translation>
    </message>
    <message>
        <source>Ctrl+Shift+C</source>
        <translation>Ctrl+Shift+C</translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts in the firmware's format.</source>
        <translation>Copia Kp, Ki, Kd, Ti, Td e Ts no formato do firmware.</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Exibir</translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation>&amp;Restaurar zoom</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Show all the data on the plots.</source>
        <translation>Mostra todos os dados nos gráficos.</translation>
    </message>
    <message>
        <source>&amp;Add to comparison</source>
        <translation>&amp;Adicionar à comparação</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Keep the current response on the plots for comparison.</source>
        <translation>Mantém a resposta atual nos gráficos para comparação.</translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation>&amp;Limpar comparação</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Remove the kept and measured responses from the plots.</source>
        <translation>Remove dos gráficos as respostas mantidas e medidas.</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aj&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About Rehab Control Workbench</source>
        <translation>&amp;Sobre o Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Version and licence.</source>
        <translation>Versão e licença.</translation>
    </message>
    <message>
        <source>Untitled patient</source>
        <translation>Paciente sem título</translation>
    </message>
    <message>
        <source>%1[*] — Rehab Control Workbench</source>
        <translation>%1[*] — Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Cannot open the patient file</source>
        <translation>Não foi possível abrir o arquivo do paciente</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 aberto</translation>
    </message>
    <message>
        <source>Cannot save the patient file</source>
        <translation>Não foi possível salvar o arquivo do paciente</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 salvo</translation>
    </message>
    <message>
        <source>Save patient</source>
        <translation>Salvar paciente</translation>
    </message>
    <message>
        <source>Open patient</source>
        <translation>Abrir paciente</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Alterações não salvas</translation>
    </message>
    <message>
        <source>The patient has changes that are not saved. Save them before going on?</source>
        <translation>O paciente tem alterações que não foram salvas. Salvá-las antes de continuar?</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Exportar relatório</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>Arquivos PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Não foi possível exportar o relatório</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Relatório gravado em %1</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exportar gráfico</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)</source>
        <translation>Imagem PNG (*.png);;Desenho SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the plot</source>
        <translation>Não foi possível exportar o gráfico</translation>
    </message>
    <message>
        <source>Plot written to %1</source>
        <translation>Gráfico gravado em %1</translation>
    </message>
    <message>
        <source>Export data</source>
        <translation>Exportar dados</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Cannot export the data</source>
        <translation>Não foi possível exportar os dados</translation>
    </message>
    <message>
        <source>Data written to %1</source>
        <translation>Dados gravados em %1</translation>
    </message>
    <message>
        <source>Import measured response</source>
        <translation>Importar resposta medida</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurement</source>
        <translation>Não foi possível importar a medição</translation>
    </message>
    <message>
        <source>About Rehab Control Workbench</source>
        <translation>Sobre o Rehab Control Workbench</translation>
    </message>
    <message>
        <source>&lt;b&gt;Rehab Control Workbench %1&lt;/b&gt;&lt;p&gt;Design, simulation and configuration of the digital PID of a neuromuscular electrical stimulator (EENM).&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later. Plots by QCustomPlot.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Rehab Control Workbench %1&lt;/b&gt;&lt;p&gt;Projeto, simulação e configuração do PID digital de um estimulador elétrico neuromuscular (EENM).&lt;/p&gt;&lt;p&gt;GPL-3.0-ou-posterior. Gráficos por QCustomPlot.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>I&amp;dentify from recording…</source>
        <translation>I&amp;dentificar a partir de um registro…</translation>
    </message>
    <message>
        <source>Fit the patient's β, ξ and ωn to a recorded stimulation step (CSV: time, stimulus, force).</source>
        <translation>Ajusta β, ξ e ωn do paciente a um degrau de estimulação registrado (CSV: tempo, estímulo, força).</translation>
    </message>
    <message>
        <source>Wheelchair</source>
        <translation>Cadeira de rodas</translation>
    </message>
    <message>
        <source>Tune the speed loops, the sip-and-puff decoder and the DSP of the wheelchair.</source>
        <translation>Ajuste as malhas de velocidade, o decodificador sopro-e-sucção e o DSP da cadeira de rodas.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::OutputLimitEditor</name>
    <message>
        <source>Limit</source>
        <translation>Limitar</translation>
    </message>
    <message>
        <source>Limit the stimulus to the largest value the clinician allows. It must lie inside the D/A converter's range.</source>
        <translation>Limita o estímulo ao maior valor que o clínico permite. Deve estar dentro da faixa do conversor D/A.</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Clinical output &amp;limit:</source>
        <translation>&amp;Limite clínico de saída:</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Nenhum</translation>
    </message>
    <message>
        <source>Conditional integration</source>
        <translation>Integração condicional</translation>
    </message>
    <message>
        <source>Back-calculation</source>
        <translation>Retrocálculo (back-calculation)</translation>
    </message>
    <message>
        <source>None, limit after the D/A (firmware)</source>
        <translation>Nenhum, limite depois do D/A (firmware)</translation>
    </message>
    <message>
        <source>How the integral stops winding up while the output is limited. The firmware has no anti-windup: its limit acts on the stimulator after the D/A, and the integrator winds up.</source>
        <translation>Como a integral deixa de acumular enquanto a saída está limitada. O firmware não tem anti-windup: seu limite atua no estimulador depois do D/A, e o integrador acumula.</translation>
    </message>
    <message>
        <source>Anti-&amp;windup:</source>
        <translation>Anti-&amp;windup:</translation>
    </message>
    <message>
        <source>As the firmware: no anti-windup. The limit clips the stimulus after the D/A, the controller does not know it, and the integral winds up while the output is limited.</source>
        <translation>Como o firmware: sem anti-windup. O limite corta o estímulo depois do D/A, o controlador não sabe disso, e a integral acumula enquanto a saída está limitada.</translation>
    </message>
    <message>
        <source>No anti-windup: the integral keeps growing while the output is limited.</source>
        <translation>Sem anti-windup: a integral continua crescendo enquanto a saída está limitada.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::PatientPanel</name>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <source>Muscle parameters measured by Law &amp; Shields (2006), thesis table 4.1.</source>
        <translation>Parâmetros musculares medidos por Law &amp; Shields (2006), tabela 4.1 da dissertação.</translation>
    </message>
    <message>
        <source>&amp;Preset:</source>
        <translation>&amp;Predefinição:</translation>
    </message>
    <message>
        <source>Patient's name</source>
        <translation>Nome do paciente</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>Número do prontuário</translation>
    </message>
    <message>
        <source>&amp;ID:</source>
        <translation>&amp;ID:</translation>
    </message>
    <message>
        <source> N·s</source>
        <translation> N·s</translation>
    </message>
    <message>
        <source>Static gain β of the muscle: force per unit of stimulus, 0.001 to %1 N·s.</source>
        <translation>Ganho estático β do músculo: força por unidade de estímulo, de 0,001 a %1 N·s.</translation>
    </message>
    <message>
        <source>Static gain &amp;β:</source>
        <translation>Ganho estático &amp;β:</translation>
    </message>
    <message>
        <source>Damping ratio ξ of the muscle response, 0.001 to %1 (below 1: oscillatory).</source>
        <translation>Coeficiente de amortecimento ξ da resposta muscular, de 0,001 a %1 (abaixo de 1: oscilatória).</translation>
    </message>
    <message>
        <source>Damping &amp;ξ:</source>
        <translation>Amortecimento &amp;ξ:</translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <source>Natural frequency ωn of the muscle, 0.001 to %1 rad/s.</source>
        <translation>Frequência natural ωn do músculo, de 0,001 a %1 rad/s.</translation>
    </message>
    <message>
        <source>Natural frequency ω&amp;n:</source>
        <translation>Frequência natural ω&amp;n:</translation>
    </message>
    <message>
        <source>The muscle force model G(s) = β ωn² / (s² + 2 ξ ωn s + ωn²) (thesis eq. 1.1).</source>
        <translation>O modelo de força muscular G(s) = β ωn² / (s² + 2 ξ ωn s + ωn²) (eq. 1.1 da dissertação).</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modelo:</translation>
    </message>
    <message>
        <source>Notes (session, electrode placement, ...)</source>
        <translation>Observações (sessão, posição dos eletrodos, ...)</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>&amp;Observações:</translation>
    </message>
    <message>
        <source>I&amp;dentify from recording…</source>
        <translation>I&amp;dentificar a partir de um registro…</translation>
    </message>
    <message>
        <source>Fit β, ξ and ωn to a recorded force response to a stimulation step (CSV: time, stimulus, force).</source>
        <translation>Ajusta β, ξ e ωn a uma resposta de força registrada a um degrau de estimulação (CSV: tempo, estímulo, força).</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::Pic18Panel</name>
    <message>
        <source>sampling time</source>
        <translation>período de amostragem</translation>
    </message>
    <message>
        <source>proportional gain</source>
        <translation>ganho proporcional</translation>
    </message>
    <message>
        <source>integral gain</source>
        <translation>ganho integral</translation>
    </message>
    <message>
        <source>derivative gain</source>
        <translation>ganho derivativo</translation>
    </message>
    <message>
        <source>target force (setpoint)</source>
        <translation>força desejada (referência)</translation>
    </message>
    <message>
        <source>timer count</source>
        <translation>contagem do temporizador</translation>
    </message>
    <message>
        <source>timer setting</source>
        <translation>ajuste do temporizador</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>There is no design to send: %1</source>
        <translation>Não há projeto para enviar: %1</translation>
    </message>
    <message>
        <source>The sampling time cannot be set on the board's timer: %1</source>
        <translation>O período de amostragem não pode ser ajustado no temporizador da placa: %1</translation>
    </message>
    <message>
        <source>The serial port of the stimulator, or the virtual stimulator to try everything without hardware.</source>
        <translation>A porta serial do estimulador, ou o estimulador virtual para experimentar tudo sem hardware.</translation>
    </message>
    <message>
        <source>Re&amp;fresh</source>
        <translation>A&amp;tualizar</translation>
    </message>
    <message>
        <source>Look again for serial ports (after plugging the cable in).</source>
        <translation>Procurar de novo as portas seriais (depois de conectar o cabo).</translation>
    </message>
    <message>
        <source>&amp;Push configuration...</source>
        <translation>&amp;Enviar configuração...</translation>
    </message>
    <message>
        <source>Send this design's values to the stimulator, then check the board's readout.</source>
        <translation>Envia os valores deste projeto ao estimulador e depois confere a leitura da placa.</translation>
    </message>
    <message>
        <source>R&amp;ead configuration</source>
        <translation>&amp;Ler configuração</translation>
    </message>
    <message>
        <source>Show what the board holds: it prints its configuration when it starts (reset it with SW1 at normal).</source>
        <translation>Mostra o que a placa guarda: ela imprime sua configuração ao iniciar (reinicie-a com SW1 em normal).</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <source>Stop now. This is safe at any moment; the result then says what the board holds.</source>
        <translation>Para agora. É seguro a qualquer momento; o resultado diz então o que a placa guarda.</translation>
    </message>
    <message>
        <source>%v of %m characters</source>
        <translation>%v de %m caracteres</translation>
    </message>
    <message>
        <source>Nothing sent yet.</source>
        <translation>Nada enviado ainda.</translation>
    </message>
    <message>
        <source>Stimulator:</source>
        <translation>Estimulador:</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Passos</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>What was exchanged (blue: sent by this computer; black: the board's texts and echoes)</source>
        <translation>O que foi trocado (azul: enviado por este computador; preto: textos e ecos da placa)</translation>
    </message>
    <message>
        <source>Virtual stimulator (no hardware needed)</source>
        <translation>Estimulador virtual (sem hardware)</translation>
    </message>
    <message>
        <source>&lt;p&gt;The virtual stimulator is a PIC18F4520 board simulated inside this program, with the thesis's firmware. It lets you try the whole procedure without hardware. The program sets its switch SW1 and resets it for you.&lt;/p&gt;&lt;p&gt;1. Press &lt;b&gt;Push configuration&lt;/b&gt; and check the values.&lt;br&gt;2. Wait for the result (about 10 s).&lt;/p&gt;&lt;p&gt;Its memory is kept in %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;O estimulador virtual é uma placa PIC18F4520 simulada dentro deste programa, com o firmware da dissertação. Ele permite experimentar todo o procedimento sem hardware. O programa ajusta a chave SW1 e reinicia a placa por você.&lt;/p&gt;&lt;p&gt;1. Pressione &lt;b&gt;Enviar configuração&lt;/b&gt; e confira os valores.&lt;br&gt;2. Aguarde o resultado (cerca de 10 s).&lt;/p&gt;&lt;p&gt;A memória dele fica em %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;1. Connect the stimulator's serial cable and switch the board on.&lt;br&gt;2. Set switch &lt;b&gt;SW1&lt;/b&gt; to &lt;b&gt;config&lt;/b&gt;.&lt;br&gt;3. Press &lt;b&gt;Push configuration&lt;/b&gt;, check the values, then press the board's &lt;b&gt;reset&lt;/b&gt; button within %1 s.&lt;br&gt;4. Wait for the result (about 10 s). Do not touch the board meanwhile.&lt;br&gt;5. Set SW1 back to &lt;b&gt;normal&lt;/b&gt; and reset the board to stimulate with the new values.&lt;/p&gt;&lt;p&gt;To see what a board holds: set SW1 to normal, press &lt;b&gt;Read configuration&lt;/b&gt; and reset the board.&lt;/p&gt;</source>
        <translation>&lt;p&gt;1. Conecte o cabo serial do estimulador e ligue a placa.&lt;br&gt;2. Coloque a chave &lt;b&gt;SW1&lt;/b&gt; em &lt;b&gt;config&lt;/b&gt;.&lt;br&gt;3. Pressione &lt;b&gt;Enviar configuração&lt;/b&gt;, confira os valores e então pressione o botão de &lt;b&gt;reset&lt;/b&gt; da placa em até %1 s.&lt;br&gt;4. Aguarde o resultado (cerca de 10 s). Não mexa na placa enquanto isso.&lt;br&gt;5. Volte SW1 para &lt;b&gt;normal&lt;/b&gt; e reinicie a placa para estimular com os novos valores.&lt;/p&gt;&lt;p&gt;Para ver o que uma placa guarda: coloque SW1 em normal, pressione &lt;b&gt;Ler configuração&lt;/b&gt; e reinicie a placa.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>The virtual stimulator cannot start.</source>
        <translation>O estimulador virtual não pode iniciar.</translation>
    </message>
    <message>
        <source>No temporary folder for its port: %1</source>
        <translation>Não há pasta temporária para a porta dele: %1</translation>
    </message>
    <message>
        <source>Virtual stimulator: SW1 set to config, board reset (%1).</source>
        <translation>Estimulador virtual: SW1 em config, placa reiniciada (%1).</translation>
    </message>
    <message>
        <source>Virtual stimulator: SW1 set to normal, board reset (%1).</source>
        <translation>Estimulador virtual: SW1 em normal, placa reiniciada (%1).</translation>
    </message>
    <message>
        <source>there is no design in this tab.</source>
        <translation>não há projeto nesta aba.</translation>
    </message>
    <message>
        <source>This design cannot be sent to the stimulator.</source>
        <translation>Este projeto não pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>Nothing was sent. Change the design until the gains can be sent, then push again.</source>
        <translation>Nada foi enviado. Altere o projeto até que os ganhos possam ser enviados e envie de novo.</translation>
    </message>
    <message>
        <source>the virtual stimulator</source>
        <translation>o estimulador virtual</translation>
    </message>
    <message>
        <source>Push the configuration?</source>
        <translation>Enviar a configuração?</translation>
    </message>
    <message>
        <source>&lt;p&gt;Send these values to %1?&lt;/p&gt;%2&lt;p&gt;The board's previous configuration is overwritten.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Enviar estes valores para %1?&lt;/p&gt;%2&lt;p&gt;A configuração anterior da placa será substituída.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Enviar</translation>
    </message>
    <message>
        <source>Push cancelled: nothing was sent.</source>
        <translation>Envio cancelado: nada foi enviado.</translation>
    </message>
    <message>
        <source>Waiting for the virtual stimulator's prompt...</source>
        <translation>Aguardando o pedido do estimulador virtual...</translation>
    </message>
    <message>
        <source>Waiting for the board's prompt: set SW1 to config and reset the board now.</source>
        <translation>Aguardando o pedido da placa: coloque SW1 em config e reinicie a placa agora.</translation>
    </message>
    <message>
        <source>Waiting for the virtual stimulator's readout...</source>
        <translation>Aguardando a leitura do estimulador virtual...</translation>
    </message>
    <message>
        <source>Waiting for the board's readout: set SW1 to normal and reset the board now.</source>
        <translation>Aguardando a leitura da placa: coloque SW1 em normal e reinicie a placa agora.</translation>
    </message>
    <message>
        <source>All %1 characters were echoed; checking the board's readout...</source>
        <translation>Os %1 caracteres foram ecoados; conferindo a leitura da placa...</translation>
    </message>
    <message>
        <source>Sending %1: character %2 of %3.</source>
        <translation>Enviando %1: caractere %2 de %3.</translation>
    </message>
    <message>
        <source>%1 of %2 characters confirmed by their echo, in %3 s.</source>
        <translation>%1 de %2 caracteres confirmados pelo eco, em %3 s.</translation>
    </message>
    <message>
        <source>%1: sent %2, the board holds %3.</source>
        <translation>%1: enviado %2, a placa guarda %3.</translation>
    </message>
    <message>
        <source>%1: sent %2, not stored; the board uses its default %3.</source>
        <translation>%1: enviado %2, não gravado; a placa usa seu padrão %3.</translation>
    </message>
    <message>
        <source>%1: not confirmed.</source>
        <translation>%1: não confirmado.</translation>
    </message>
    <message>
        <source>Verified: the stimulator holds exactly the values of this design.</source>
        <translation>Verificado: o estimulador guarda exatamente os valores deste projeto.</translation>
    </message>
    <message>
        <source>NOT verified: the stimulator does not hold this design. Do not use it on a patient.</source>
        <translation>NÃO verificado: o estimulador não guarda este projeto. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>NOT verified: the push broke off; the stimulator holds a partial configuration. Do not use it on a patient.</source>
        <translation>NÃO verificado: o envio foi interrompido; o estimulador guarda uma configuração parcial. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>NOT verified: nothing was stored.</source>
        <translation>NÃO verificado: nada foi gravado.</translation>
    </message>
    <message>
        <source>Cancelled: the stimulator holds a partial configuration. Do not use it on a patient.</source>
        <translation>Cancelado: o estimulador guarda uma configuração parcial. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>Cancelled: nothing was stored.</source>
        <translation>Cancelado: nada foi gravado.</translation>
    </message>
    <message>
        <source>The audit log could not be written: %1</source>
        <translation>O registro de auditoria não pôde ser gravado: %1</translation>
    </message>
    <message>
        <source>Configuration verified.</source>
        <translation>Configuração verificada.</translation>
    </message>
    <message>
        <source>Configuration NOT verified.</source>
        <translation>Configuração NÃO verificada.</translation>
    </message>
    <message>
        <source>The board's configuration could not be read.</source>
        <translation>A configuração da placa não pôde ser lida.</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>%1 = %2 (not stored: the firmware's default)</source>
        <translation>%1 = %2 (não gravado: padrão do firmware)</translation>
    </message>
    <message>
        <source>%1: this design has %2, the board %3.</source>
        <translation>%1: este projeto tem %2, a placa %3.</translation>
    </message>
    <message>
        <source>The board holds exactly the values of this design.</source>
        <translation>A placa guarda exatamente os valores deste projeto.</translation>
    </message>
    <message>
        <source>The board does NOT hold the values of this design.</source>
        <translation>A placa NÃO guarda os valores deste projeto.</translation>
    </message>
    <message>
        <source>The board holds:</source>
        <translation>A placa guarda:</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ResponsePlot</name>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to reset the view.</source>
        <translation>Arraste para mover, use a roda para zoom, clique duplo para restaurar a vista.</translation>
    </message>
    <message>
        <source>Rehab Control Workbench plot</source>
        <translation>Gráfico do Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Unknown image type "%1": use a file name ending in .png, .svg or .pdf.</source>
        <translation>Tipo de imagem desconhecido "%1": use um nome de arquivo terminado em .png, .svg ou .pdf.</translation>
    </message>
    <message>
        <source>Could not write the plot to %1; check that the folder exists and is writable.</source>
        <translation>Não foi possível gravar o gráfico em %1; verifique se a pasta existe e permite gravação.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ResultsPanel</name>
    <message>
        <source>PID gains (as sent to the stimulator)</source>
        <translation>Ganhos do PID (como enviados ao estimulador)</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Proportional gain</source>
        <translation>Ganho proporcional</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>Integral gain [1/s]</source>
        <translation>Ganho integral [1/s]</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source>Derivative gain [s]</source>
        <translation>Ganho derivativo [s]</translation>
    </message>
    <message>
        <source>Ti</source>
        <translation>Ti</translation>
    </message>
    <message>
        <source>Integral time Ti = Kp/Ki [s]</source>
        <translation>Tempo integral Ti = Kp/Ki [s]</translation>
    </message>
    <message>
        <source>Td</source>
        <translation>Td</translation>
    </message>
    <message>
        <source>Derivative time Td = Kd/Kp [s]</source>
        <translation>Tempo derivativo Td = Kd/Kp [s]</translation>
    </message>
    <message>
        <source>Ts</source>
        <translation>Ts</translation>
    </message>
    <message>
        <source>Sampling time as sent to the stimulator [s]</source>
        <translation>Tempo de amostragem como enviado ao estimulador [s]</translation>
    </message>
    <message>
        <source>Copy all</source>
        <translation>Copiar tudo</translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts to the clipboard (Ctrl+Shift+C).</source>
        <translation>Copia Kp, Ki, Kd, Ti, Td e Ts para a área de transferência (Ctrl+Shift+C).</translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation>Resposta ao degrau simulada</translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation>Implementação digital</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Copiar</translation>
    </message>
    <message>
        <source>Copy %1 to the clipboard</source>
        <translation>Copia %1 para a área de transferência</translation>
    </message>
    <message>
        <source>No design:</source>
        <translation>Sem projeto:</translation>
    </message>
    <message>
        <source>Not simulated:</source>
        <translation>Não simulado:</translation>
    </message>
    <message>
        <source>The PID gains were computed. The simulated settling time is %1 s for the %2 % criterion.</source>
        <translation>Os ganhos do PID foram calculados. O tempo de estabelecimento simulado é de %1 s para o critério de %2 %.</translation>
    </message>
    <message>
        <source>The PID gains were computed, but the simulated response does not settle within %1 s.</source>
        <translation>Os ganhos do PID foram calculados, mas a resposta simulada não se estabelece em %1 s.</translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation>Tempo de subida (%1-%2 %)</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation>Tempo de estabelecimento (±%1 %)</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>não estabelecido</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>Peak</source>
        <translation>Pico</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 em %2</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Final value</source>
        <translation>Valor final</translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation>Erro em regime permanente</translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation>Faixa do sinal de força</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 a %2</translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation>Faixa da saída do controlador</translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation>Bits necessários no A/D</translation>
    </message>
    <message>
        <source>%1 (exactly %2)</source>
        <translation>%1 (exatamente %2)</translation>
    </message>
    <message>
        <source>log2(range / precision), thesis eq. 2.7</source>
        <translation>log2(faixa / precisão), eq. 2.7 da dissertação</translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation>Bits necessários no D/A</translation>
    </message>
    <message>
        <source>log2(range × static gain / precision), thesis eq. 2.8</source>
        <translation>log2(faixa × ganho estático / precisão), eq. 2.8 da dissertação</translation>
    </message>
    <message>
        <source>Word length</source>
        <translation>Comprimento de palavra</translation>
    </message>
    <message>
        <source>%1 bits (%2 = 2^%3)</source>
        <translation>%1 bits (%2 = 2^%3)</translation>
    </message>
    <message>
        <source>The smallest of Kp, Ki, Kd and Ki·Ts needs ceil(−log2) mantissa bits plus a sign bit.</source>
        <translation>O menor de Kp, Ki, Kd e Ki·Ts precisa de ceil(−log2) bits de mantissa mais um bit de sinal.</translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation>Incrementos N do Timer 0</translation>
    </message>
    <message>
        <source>N = Ts × f / 4, loaded as 65536 − N</source>
        <translation>N = Ts × f / 4, carregado como 65536 − N</translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation>Prescaler / código T0CON</translation>
    </message>
    <message>
        <source>1:%1 / %2</source>
        <translation>1:%1 / %2</translation>
    </message>
    <message>
        <source>The firmware writes T0CON = 0x80 + code.</source>
        <translation>O firmware escreve T0CON = 0x80 + código.</translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation>Período de amostragem real</translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation>Timer 0</translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation>Nenhum aviso: o projeto pode ser enviado ao estimulador.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::RobustnessView</name>
    <message>
        <source>Family of patients</source>
        <translation>Família de pacientes</translation>
    </message>
    <message>
        <source>Uncertainty of the static gain β, around the patient's value.</source>
        <translation>Incerteza do ganho estático β, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>Uncertainty of the damping ξ, around the patient's value.</source>
        <translation>Incerteza do amortecimento ξ, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>Uncertainty of the natural frequency ωn, around the patient's value.</source>
        <translation>Incerteza da frequência natural ωn, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>β range:</source>
        <translation>Faixa de β:</translation>
    </message>
    <message>
        <source>ξ range:</source>
        <translation>Faixa de ξ:</translation>
    </message>
    <message>
        <source>ωn range:</source>
        <translation>Faixa de ωn:</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Monte Carlo</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Grade</translation>
    </message>
    <message>
        <source>Monte Carlo draws patients at random in the ranges (the same seed gives the same patients); the grid takes every combination of evenly spaced values.</source>
        <translation>Monte Carlo sorteia pacientes nas faixas (a mesma semente dá os mesmos pacientes); a grade toma todas as combinações de valores igualmente espaçados.</translation>
    </message>
    <message>
        <source>Sampling:</source>
        <translation>Amostragem:</translation>
    </message>
    <message>
        <source>How many patients to draw (200 take about a tenth of a second).</source>
        <translation>Quantos pacientes sortear (200 levam cerca de um décimo de segundo).</translation>
    </message>
    <message>
        <source>Patients:</source>
        <translation>Pacientes:</translation>
    </message>
    <message>
        <source>The random seed: the same seed gives the same family.</source>
        <translation>A semente aleatória: a mesma semente dá a mesma família.</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Semente:</translation>
    </message>
    <message>
        <source>Values per parameter; the grid has this number cubed patients.</source>
        <translation>Valores por parâmetro; a grade tem este número ao cubo de pacientes.</translation>
    </message>
    <message>
        <source>Grid points:</source>
        <translation>Pontos da grade:</translation>
    </message>
    <message>
        <source>&amp;Run robustness</source>
        <translation>&amp;Simular robustez</translation>
    </message>
    <message>
        <source>Simulate the current design on every patient of the family.</source>
        <translation>Simula o projeto atual em cada paciente da família.</translation>
    </message>
    <message>
        <source>Set the ranges and press Run.</source>
        <translation>Defina as faixas e clique em Simular.</translation>
    </message>
    <message>
        <source>The patient or the design changed since this run: press Run again. The report leaves an out-of-date run out.</source>
        <translation>O paciente ou o projeto mudou desde esta simulação: simule de novo. O relatório omite uma simulação desatualizada.</translation>
    </message>
    <message>
        <source>Simulating the family…</source>
        <translation>Simulando a família…</translation>
    </message>
    <message>
        <source>%1 patients simulated in %2 ms.</source>
        <translation>%1 pacientes simulados em %2 ms.</translation>
    </message>
    <message>
        <source>Meeting the specification: &lt;b&gt;%1 %&lt;/b&gt;</source>
        <translation>Atendem à especificação: &lt;b&gt;%1 %&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Unstable or never settling: %1</source>
        <translation>Instáveis ou sem acomodação: %1</translation>
    </message>
    <message>
        <source>D/A wrap-around: %1</source>
        <translation>Estouro circular do D/A: %1</translation>
    </message>
    <message>
        <source>Gains: Kp = %1, Ki = %2, Kd = %3</source>
        <translation>Ganhos: Kp = %1, Ki = %2, Kd = %3</translation>
    </message>
    <message>
        <source>Settling time [s]:</source>
        <translation>Tempo de acomodação [s]:</translation>
    </message>
    <message>
        <source>Overshoot [%]:</source>
        <translation>Sobressinal [%]:</translation>
    </message>
    <message>
        <source>Steady-state error:</source>
        <translation>Erro em regime permanente:</translation>
    </message>
    <message>
        <source>Peak output [V]:</source>
        <translation>Saída de pico [V]:</translation>
    </message>
    <message>
        <source>Worst patient: %1 (settling %2 s, overshoot %3 %)</source>
        <translation>Pior paciente: %1 (acomodação %2 s, sobressinal %3 %)</translation>
    </message>
    <message>
        <source>Robustness: %1 % of %2 patients meet the specification.</source>
        <translation>Robustez: %1 % de %2 pacientes atendem à especificação.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SpecPanel</name>
    <message>
        <source> bits</source>
        <translation> bits</translation>
    </message>
    <message>
        <source>Specifications of the digital PID</source>
        <translation>Especificações do controlador digital PID</translation>
    </message>
    <message>
        <source> MHz</source>
        <translation> MHz</translation>
    </message>
    <message>
        <source>Clock of the microcontroller, 0.001 to 1000 MHz (the PIC18F4520 board: 40 MHz).</source>
        <translation>Frequência do microcontrolador, de 0,001 a 1000 MHz (a placa do PIC18F4520: 40 MHz).</translation>
    </message>
    <message>
        <source>&amp;Clock:</source>
        <translation>&amp;Frequência:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Sampling time Ts of the controller, up to 10 s (thesis: 0.001 s).</source>
        <translation>Tempo de amostragem Ts do controlador, até 10 s (dissertação: 0,001 s).</translation>
    </message>
    <message>
        <source>Sampling &amp;time Ts:</source>
        <translation>&amp;Tempo de amostragem Ts:</translation>
    </message>
    <message>
        <source>Settling time the design aims at (thesis: 3 or 4 s).</source>
        <translation>Tempo de estabelecimento que o projeto busca (dissertação: 3 ou 4 s).</translation>
    </message>
    <message>
        <source>Desired &amp;settling time:</source>
        <translation>Tempo de e&amp;stabelecimento desejado:</translation>
    </message>
    <message>
        <source>z-plane: the EENM-PID program's design, the PID's zeros cancel the muscle's poles. Analog: the closed loop's poles are placed at (s + αω)(s² + 2ξωs + ω²).</source>
        <translation>Plano z: o projeto do programa EENM-PID, os zeros do PID cancelam os polos do músculo. Analógico: os polos da malha fechada são alocados em (s + αω)(s² + 2ξωs + ω²).</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Método:</translation>
    </message>
    <message>
        <source>z-plane: damping factor ψ of the EENM-PID program (1 in the thesis), 0.01 to 10.</source>
        <translation>Plano z: fator de amortecimento ψ do programa EENM-PID (1 na dissertação), de 0,01 a 10.</translation>
    </message>
    <message>
        <source>ψ (z-plane):</source>
        <translation>ψ (plano z):</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Analog: overshoot allowed, 0 to 99 %; gives the damping ξ of the closed loop.</source>
        <translation>Analógico: sobressinal permitido, de 0 a 99 %; define o amortecimento ξ da malha fechada.</translation>
    </message>
    <message>
        <source>Overshoot (analog):</source>
        <translation>Sobressinal (analógico):</translation>
    </message>
    <message>
        <source>Analog: weight α of the third pole (s + αω), 0.01 to 1000.</source>
        <translation>Analógico: peso α do terceiro polo (s + αω), de 0,01 a 1000.</translation>
    </message>
    <message>
        <source>α (analog):</source>
        <translation>α (analógico):</translation>
    </message>
    <message>
        <source>Output precision wanted, as a percentage of the setpoint; sizes the converters (thesis: 1 %).</source>
        <translation>Precisão desejada na saída, em porcentagem da referência; dimensiona os conversores (dissertação: 1 %).</translation>
    </message>
    <message>
        <source>&amp;Precision:</source>
        <translation>P&amp;recisão:</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulação</translation>
    </message>
    <message>
        <source>Ideal (as the design assumes)</source>
        <translation>Ideal (como o projeto supõe)</translation>
    </message>
    <message>
        <source>Firmware (PIC18F4520 as programmed)</source>
        <translation>Firmware (PIC18F4520 como programado)</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <source>Ideal: no converters, double precision, derivative on the error. Firmware: the 10-bit converters, 32-bit float, derivative on the measurement, the gains as the firmware reads them and the timer's real period.</source>
        <translation>Ideal: sem conversores, precisão dupla, derivada sobre o erro. Firmware: os conversores de 10 bits, float de 32 bits, derivada sobre a medição, os ganhos como o firmware os lê e o período real do timer.</translation>
    </message>
    <message>
        <source>Pr&amp;eset:</source>
        <translation>Pr&amp;edefinição:</translation>
    </message>
    <message>
        <source>Simulated time, 0.01 to 1000 s.</source>
        <translation>Tempo simulado, de 0,01 a 1000 s.</translation>
    </message>
    <message>
        <source>&amp;Duration:</source>
        <translation>&amp;Duração:</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Step of the reference, in volts of the force signal (1 V in the thesis).</source>
        <translation>Degrau da referência, em volts do sinal de força (1 V na dissertação).</translation>
    </message>
    <message>
        <source>Set&amp;point:</source>
        <translation>Re&amp;ferência:</translation>
    </message>
    <message>
        <source>The z-plane design assumes the derivative on the error; the firmware takes it on the measurement, which avoids the kick at the step.</source>
        <translation>O projeto no plano z supõe a derivada sobre o erro; o firmware a calcula sobre a medição, o que evita o pico no degrau.</translation>
    </message>
    <message>
        <source>Deri&amp;vative:</source>
        <translation>Deri&amp;vada:</translation>
    </message>
    <message>
        <source>Number format of the controller's computations.</source>
        <translation>Formato numérico dos cálculos do controlador.</translation>
    </message>
    <message>
        <source>&amp;Arithmetic:</source>
        <translation>&amp;Aritmética:</translation>
    </message>
    <message>
        <source>Gains as the firmware reads them (5 digits)</source>
        <translation>Ganhos como o firmware os lê (5 dígitos)</translation>
    </message>
    <message>
        <source>Round Ts and the gains to the 11 characters sent to the stimulator.</source>
        <translation>Arredonda Ts e os ganhos para os 11 caracteres enviados ao estimulador.</translation>
    </message>
    <message>
        <source>Sample at the timer's real period</source>
        <translation>Amostrar no período real do timer</translation>
    </message>
    <message>
        <source>Run the muscle at the period Timer 0 really produces, which may differ from Ts.</source>
        <translation>Simula o músculo no período que o Timer 0 realmente produz, que pode diferir de Ts.</translation>
    </message>
    <message>
        <source>A/D</source>
        <translation>A/D</translation>
    </message>
    <message>
        <source>Simulate the A/D converter that reads the force sensor.</source>
        <translation>Simula o conversor A/D que lê o sensor de força.</translation>
    </message>
    <message>
        <source>A/D resolution, 1 to 24 bits (PIC18F4520: 10).</source>
        <translation>Resolução do A/D, de 1 a 24 bits (PIC18F4520: 10).</translation>
    </message>
    <message>
        <source>Lowest voltage the A/D reads.</source>
        <translation>Menor tensão que o A/D lê.</translation>
    </message>
    <message>
        <source>Highest voltage the A/D reads.</source>
        <translation>Maior tensão que o A/D lê.</translation>
    </message>
    <message>
        <source>D/A</source>
        <translation>D/A</translation>
    </message>
    <message>
        <source>Simulate the D/A converter that drives the stimulator.</source>
        <translation>Simula o conversor D/A que aciona o estimulador.</translation>
    </message>
    <message>
        <source>D/A resolution, 1 to 24 bits (the board: 10).</source>
        <translation>Resolução do D/A, de 1 a 24 bits (a placa: 10).</translation>
    </message>
    <message>
        <source>Lowest voltage of the D/A output.</source>
        <translation>Menor tensão da saída do D/A.</translation>
    </message>
    <message>
        <source>Highest voltage of the D/A output.</source>
        <translation>Maior tensão da saída do D/A.</translation>
    </message>
    <message>
        <source>Converters:</source>
        <translation>Conversores:</translation>
    </message>
    <message>
        <source>What the D/A does with a value beyond its range. The firmware does not clamp: the code wraps around and the output jumps.</source>
        <translation>O que o D/A faz com um valor fora da sua faixa. O firmware não limita: o código dá a volta e a saída salta.</translation>
    </message>
    <message>
        <source>D/A out of range:</source>
        <translation>D/A fora da faixa:</translation>
    </message>
    <message>
        <source>Settling band for the settling time, 0.1 to 20 % of the final value (2 % by default; the thesis quotes 1 %).</source>
        <translation>Faixa de estabelecimento para o tempo de estabelecimento, de 0,1 a 20 % do valor final (2 % por padrão; a dissertação usa 1 %).</translation>
    </message>
    <message>
        <source>Settling &amp;band:</source>
        <translation>&amp;Faixa de estabelecimento:</translation>
    </message>
</context>
</TS>
